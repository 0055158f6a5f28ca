// SVG and DXF outlines out; DXF in (svg_read.cpp reads SVG).
#include <versor/error.h>
#include <versor/io.h>
#include <versor/outline.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "io/io_util.h"
#include "io/outline_util.h"

namespace versor {

namespace fs = std::filesystem;
using io_detail::append_exact;

std::optional<OutlineFormat> outline_format_from_extension(const fs::path& path) {
  const std::string ext = path.extension().string();
  if (io_detail::equals_ignoring_case(ext, ".svg")) return OutlineFormat::Svg;
  if (io_detail::equals_ignoring_case(ext, ".dxf")) return OutlineFormat::Dxf;
  return std::nullopt;
}

std::string svg_text(const Polygon2& p) {
  const Box2 b = bounds(p);
  const double x0 = b.empty ? 0 : b.min.x;
  const double w = b.empty ? 1 : std::max(b.max.x - b.min.x, 1e-9);
  const double h = b.empty ? 1 : std::max(b.max.y - b.min.y, 1e-9);
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
  append_exact(s, w);
  s += "mm\" height=\"";
  append_exact(s, h);
  s += "mm\" viewBox=\"";
  // y up: the user coordinate is -y, so the viewBox starts at -max.y.
  append_exact(s, x0);
  s += ' ';
  append_exact(s, b.empty ? 0 : -b.max.y);
  s += ' ';
  append_exact(s, w);
  s += ' ';
  append_exact(s, h);
  s += "\">\n<path fill-rule=\"evenodd\" fill=\"black\" stroke=\"none\" d=\"";
  for (const auto& ring : p.rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      s += i == 0 ? "M " : " L ";
      append_exact(s, ring[i].x);
      s += ' ';
      append_exact(s, ring[i].y == 0 ? 0.0 : -ring[i].y);
    }
    s += " Z\n";
  }
  s += "\"/>\n</svg>\n";
  return s;
}

std::string dxf_text(const Polygon2& p) {
  std::string s = "0\nSECTION\n2\nENTITIES\n";
  for (const auto& ring : p.rings) {
    s += "0\nLWPOLYLINE\n8\n0\n90\n";
    io_detail::append_integer(s, ring.size());
    s += "\n70\n1\n";
    for (Vec2 v : ring) {
      s += "10\n";
      append_exact(s, v.x);
      s += "\n20\n";
      append_exact(s, v.y);
      s += '\n';
    }
  }
  s += "0\nENDSEC\n0\nEOF\n";
  return s;
}

void write_outline(const fs::path& path, const Polygon2& p, OutlineFormat format) {
  const std::string text = format == OutlineFormat::Svg ? svg_text(p) : dxf_text(p);
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

std::vector<Polygon2> read_outline(const fs::path& path, const OutlineRead& options) {
  const auto format = outline_format_from_extension(path);
  if (!format) fail(ErrorCode::InvalidArgument, path.string() + ": not an .svg or .dxf file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(ErrorCode::Io, "cannot open " + path.string());
  const std::string text =
      io_detail::read_all(in, path.string(), ReadLimits{std::size_t{256} << 20});
  if (*format == OutlineFormat::Svg) return parse_svg(text, options, path.string());
  return {parse_dxf(text, options, path.string())};
}

namespace {

// One DXF entity: its type, the line of its name, and its group codes.
struct Entity {
  std::string type;
  std::size_t line = 0;
  std::vector<std::pair<int, std::string>> groups;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

}  // namespace

Polygon2 parse_dxf(std::string_view text, const OutlineRead& options, const std::string& name) {
  using io_detail::line_error;
  // Group code / value pairs, line by line.
  std::vector<Entity> entities;
  std::size_t line = 0, pos = 0;
  auto next_line = [&](std::string_view& out) {
    if (pos >= text.size()) return false;
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    out = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line;
    return true;
  };
  bool in_entities = false, saw_entities = false;
  std::string_view code_text, value;
  std::string section_name_pending;
  bool expect_section_name = false;
  while (next_line(code_text)) {
    const std::size_t code_line = line;
    if (!next_line(value)) line_error(name, code_line, "a group code without a value");
    std::int64_t code = 0;
    if (io_detail::parse_integer(code_text, code) != io_detail::Parsed::Ok || code < 0 ||
        code > 1071) {
      line_error(name, code_line, "expected a DXF group code, got " + io_detail::quote(code_text));
    }
    if (code == 0) {
      expect_section_name = value == "SECTION";
      if (value == "ENDSEC") in_entities = false;
      if (value == "EOF") break;
      if (in_entities) entities.push_back({std::string(value), code_line + 1, {}});
      continue;
    }
    if (expect_section_name && code == 2) {
      in_entities = value == "ENTITIES" || value == "BLOCKS";
      // Blocks are drawn only where inserted; keep to ENTITIES.
      in_entities = value == "ENTITIES";
      saw_entities = saw_entities || in_entities;
      expect_section_name = false;
      continue;
    }
    if (in_entities && !entities.empty()) {
      if (entities.back().groups.size() > 10'000'000)
        line_error(name, code_line, "an entity with too many values", ErrorCode::Limit);
      entities.back().groups.emplace_back(static_cast<int>(code), std::string(value));
    }
  }
  if (!saw_entities) line_error(name, line, "no ENTITIES section: not a DXF drawing");

  outline_detail::Rings rings(name, options.resolution);
  auto number = [&](const Entity& e, const std::string& v) {
    double d = 0;
    if (io_detail::parse_number(v, d) != io_detail::Parsed::Ok || !std::isfinite(d) ||
        std::fabs(d) > 1e9) {
      line_error(name, e.line, e.type + " has a bad number " + io_detail::quote(v));
    }
    return d;
  };
  auto layer_ok = [&](const Entity& e) {
    if (options.layer.empty()) return true;
    for (const auto& [c, v] : e.groups)
      if (c == 8) return v == options.layer;
    return options.layer == "0";
  };
  std::vector<std::string> layers_seen;
  for (std::size_t i = 0; i < entities.size(); ++i) {
    const Entity& e = entities[i];
    for (const auto& [c, v] : e.groups) {
      if (c == 8 && std::find(layers_seen.begin(), layers_seen.end(), v) == layers_seen.end() &&
          layers_seen.size() < 64)
        layers_seen.push_back(v);
    }
    if (e.type == "POLYLINE") {
      // Its VERTEX entities follow until SEQEND.
      std::vector<Vec2> pts;
      std::vector<double> bulges;
      int flags = 0;
      for (const auto& [c, v] : e.groups)
        if (c == 70) flags = static_cast<int>(number(e, v));
      std::size_t j = i + 1;
      for (; j < entities.size() && entities[j].type == "VERTEX"; ++j) {
        Vec2 p;
        double bulge = 0;
        for (const auto& [c, v] : entities[j].groups) {
          if (c == 10) p.x = number(entities[j], v);
          if (c == 20) p.y = number(entities[j], v);
          if (c == 42) bulge = number(entities[j], v);
        }
        pts.push_back(p);
        bulges.push_back(bulge);
      }
      if (j < entities.size() && entities[j].type == "SEQEND") ++j;
      i = j - 1;
      if (layer_ok(e)) rings.polyline(pts, bulges, (flags & 1) != 0, e.line);
      continue;
    }
    if (!layer_ok(e)) continue;
    if (e.type == "LWPOLYLINE") {
      std::vector<Vec2> pts;
      std::vector<double> bulges;
      int flags = 0;
      for (const auto& [c, v] : e.groups) {
        if (c == 70) flags = static_cast<int>(number(e, v));
        if (c == 10) {
          pts.push_back({number(e, v), 0});
          bulges.push_back(0);
        }
        if (c == 20 && !pts.empty()) pts.back().y = number(e, v);
        if (c == 42 && !bulges.empty()) bulges.back() = number(e, v);
      }
      rings.polyline(pts, bulges, (flags & 1) != 0, e.line);
    } else if (e.type == "LINE") {
      Vec2 a, b;
      for (const auto& [c, v] : e.groups) {
        if (c == 10) a.x = number(e, v);
        if (c == 20) a.y = number(e, v);
        if (c == 11) b.x = number(e, v);
        if (c == 21) b.y = number(e, v);
      }
      rings.segment({a, b}, e.line);
    } else if (e.type == "ARC" || e.type == "CIRCLE") {
      Vec2 c0;
      double r = 0, a0 = 0, a1 = 360;
      for (const auto& [c, v] : e.groups) {
        if (c == 10) c0.x = number(e, v);
        if (c == 20) c0.y = number(e, v);
        if (c == 40) r = number(e, v);
        if (c == 50) a0 = number(e, v);
        if (c == 51) a1 = number(e, v);
      }
      if (!(r > 0)) line_error(name, e.line, e.type + " needs a positive radius");
      if (e.type == "CIRCLE") {
        rings.circle(c0, r, e.line);
      } else {
        while (a1 <= a0) a1 += 360;  // counter-clockwise from a0 to a1
        rings.segment(rings.arc(c0, r, a0, a1), e.line);
      }
    }
  }
  Polygon2 p = rings.finish();
  if (p.rings.empty() && !options.layer.empty()) {
    std::string known;
    for (const auto& l : layers_seen) known += (known.empty() ? "" : ", ") + l;
    fail(ErrorCode::Geometry, name + ": no outline on layer '" + options.layer +
                                  "' (layers: " + (known.empty() ? "none" : known) + ")");
  }
  return p;
}

}  // namespace versor

namespace versor::outline_detail {

void Rings::count(std::size_t n) {
  points_ += n;
  if (points_ > kMaxOutlinePoints)
    fail(ErrorCode::Limit, name_ + ": more than 20 million outline points");
}

std::vector<Vec2> Rings::arc(Vec2 c, double r, double a0, double a1) const {
  const double sweep = a1 - a0;
  const int around = circle_segments(r, resolution_);
  const int n = std::max(1, static_cast<int>(std::ceil(around * std::fabs(sweep) / 360 - 1e-9)));
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const double a = (a0 + sweep * i / n) * std::numbers::pi / 180;
    out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return out;
}

void Rings::circle(Vec2 c, double r, std::size_t line) {
  std::vector<Vec2> pts = arc(c, r, 0, 360);
  pts.pop_back();
  ring(std::move(pts), line);
}

void Rings::polyline(const std::vector<Vec2>& points, const std::vector<double>& bulges,
                     bool closed, std::size_t line) {
  std::vector<Vec2> out;
  const std::size_t n = points.size();
  const std::size_t edges = closed ? n : (n ? n - 1 : 0);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(points[i]);
    if (i >= edges) continue;
    const double b = i < bulges.size() ? bulges[i] : 0;
    if (b == 0) continue;
    // A bulge: the arc through points[i] and the next point with included
    // angle 4·atan(b), counter-clockwise for b > 0.
    const Vec2 p = points[i], q = points[(i + 1) % n];
    const double chord = std::hypot(q.x - p.x, q.y - p.y);
    if (chord == 0) continue;
    const double theta = 4 * std::atan(b);
    const double r = chord / (2 * std::sin(std::fabs(theta) / 2));
    // The centre: from the chord's middle, along its normal (left for b > 0).
    const Vec2 mid{(p.x + q.x) / 2, (p.y + q.y) / 2};
    const double h =
        r * std::cos(std::fabs(theta) / 2) * (std::fabs(theta) > std::numbers::pi ? -1 : 1);
    const Vec2 left{-(q.y - p.y) / chord, (q.x - p.x) / chord};
    const double side = b > 0 ? 1 : -1;
    const Vec2 c{mid.x + left.x * h * side, mid.y + left.y * h * side};
    const double a0 = std::atan2(p.y - c.y, p.x - c.x) * 180 / std::numbers::pi;
    const double sweep = theta * 180 / std::numbers::pi;
    std::vector<Vec2> a = arc(c, r, a0, a0 + sweep);
    out.insert(out.end(), a.begin() + 1, a.end() - 1);  // its ends are the points themselves
  }
  count(out.size());
  if (closed) {
    ring(std::move(out), line);
  } else {
    segment(std::move(out), line);
  }
}

void Rings::ring(std::vector<Vec2> points, std::size_t) {
  count(points.size());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  while (points.size() > 1 && points.front() == points.back()) points.pop_back();
  if (points.size() >= 3 && signed_area(points) != 0) closed_.rings.push_back(std::move(points));
}

void Rings::segment(std::vector<Vec2> points, std::size_t line) {
  count(points.size());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 2) return;
  if (points.front() == points.back()) {
    ring(std::move(points), line);
    return;
  }
  open_.push_back({std::move(points), line});
}

Polygon2 Rings::finish() {
  // Ends meet when within a millionth of the drawing's size (files round).
  Box2 box;
  for (const Piece& p : open_) {
    for (Vec2 v : p.points) {
      if (box.empty) {
        box = {v, v, false};
      } else {
        box.min = {std::min(box.min.x, v.x), std::min(box.min.y, v.y)};
        box.max = {std::max(box.max.x, v.x), std::max(box.max.y, v.y)};
      }
    }
  }
  const double eps =
      box.empty ? 0 : 1e-6 * std::max({1.0, box.max.x - box.min.x, box.max.y - box.min.y});
  auto near = [&](Vec2 a, Vec2 b) {
    return std::fabs(a.x - b.x) <= eps && std::fabs(a.y - b.y) <= eps;
  };
  // Piece ends in cells of 2·eps: an end meets another in its cell or a neighbour.
  const double cell = eps > 0 ? 2 * eps : 1;
  auto cell_of = [&](Vec2 v) {
    return std::pair<std::int64_t, std::int64_t>{static_cast<std::int64_t>(std::floor(v.x / cell)),
                                                 static_cast<std::int64_t>(std::floor(v.y / cell))};
  };
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>> ends;
  for (std::size_t i = 0; i < open_.size(); ++i) {
    ends[cell_of(open_[i].points.front())].push_back(i);
    ends[cell_of(open_[i].points.back())].push_back(i);
  }
  std::vector<bool> used(open_.size(), false);
  // An unused piece with an end near v, or open_.size().
  auto find = [&](Vec2 v) {
    const auto [cx, cy] = cell_of(v);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = ends.find({cx + dx, cy + dy});
        if (it == ends.end()) continue;
        for (std::size_t j : it->second) {
          if (!used[j] && (near(v, open_[j].points.front()) || near(v, open_[j].points.back())))
            return j;
        }
      }
    }
    return open_.size();
  };
  for (std::size_t i = 0; i < open_.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    std::vector<Vec2> chain = open_[i].points;
    while (!near(chain.front(), chain.back())) {
      const std::size_t j = find(chain.back());
      if (j == open_.size()) break;
      const auto& q = open_[j].points;
      if (near(chain.back(), q.front())) {
        chain.insert(chain.end(), q.begin() + 1, q.end());
      } else {
        chain.insert(chain.end(), q.rbegin() + 1, q.rend());
      }
      used[j] = true;
    }
    if (!near(chain.front(), chain.back())) {
      fail(ErrorCode::Geometry, name_ + ": line " + std::to_string(open_[i].line) +
                                    ": an outline that does not close (it ends at (" +
                                    format_number(chain.back().x) + ", " +
                                    format_number(chain.back().y) + "), away from its start)");
    }
    chain.pop_back();
    ring(std::move(chain), open_[i].line);
  }
  open_.clear();
  return std::move(closed_);
}

}  // namespace versor::outline_detail
