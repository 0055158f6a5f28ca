// Private to the outline readers (outline.cpp, svg_read.cpp): closed rings
// and open pieces collected from a drawing, curves flattened by the
// circle rules, pieces chained end to end into rings.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <versor/geometry.h>
#include <versor/polygon.h>

namespace versor::outline_detail {

// The most points a drawing may give: past it, Error(Limit).
inline constexpr std::size_t kMaxOutlinePoints = 20'000'000;

class Rings {
 public:
  Rings(std::string name, Resolution resolution)
      : name_(std::move(name)), resolution_(resolution) {}
  // A closed ring (or an open chain, when !closed) of points with DXF bulges
  // (tan of a quarter of each segment's arc angle, counter-clockwise > 0).
  void polyline(const std::vector<Vec2>& points, const std::vector<double>& bulges, bool closed,
                std::size_t line);
  void ring(std::vector<Vec2> points, std::size_t line);     // closed
  void segment(std::vector<Vec2> points, std::size_t line);  // open: chained in finish()
  void circle(Vec2 c, double r, std::size_t line);
  // Points of the arc from a0 to a1 degrees (counter-clockwise when a1 > a0),
  // both ends included, with the segments a full circle of radius r gets.
  std::vector<Vec2> arc(Vec2 c, double r, double a0, double a1) const;
  // The rings: closed ones, then the open pieces joined where their ends
  // meet (Error(Geometry) naming the line of a piece left open).
  Polygon2 finish();

 private:
  void count(std::size_t n);
  std::string name_;
  Resolution resolution_;
  std::size_t points_ = 0;
  Polygon2 closed_;
  struct Piece {
    std::vector<Vec2> points;
    std::size_t line;
  };
  std::vector<Piece> open_;
};

}  // namespace versor::outline_detail
