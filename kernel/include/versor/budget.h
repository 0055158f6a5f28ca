// The limits one evaluation runs under, passed explicitly into every kernel
// call that may work long (evaluation, booleans, minkowski sums, export):
// a deadline, a stop request from another thread, and a geometry limit.
//
// A plain value, cheap to copy; the default budget limits nothing. It also
// carries the one choice evaluation makes for the whole run (which boolean
// engine) and where notes for people go. Kernel
// code calls check() in its long loops and hands the budget on to what it
// calls, including tasks on other threads (versor/parallel.h). The messages
// are the front end's to choose, so that they can name its own flags.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <limits>
#include <stop_token>
#include <string>

namespace versor {

struct Budget {
  using Clock = std::chrono::steady_clock;

  // @name Time: check() throws Error(Limit, deadline_message) once the clock
  // passes the deadline ("" says "time limit reached").
  Clock::time_point deadline = Clock::time_point::max();
  std::string deadline_message;

  // @name Cancellation: a stop requested through the token's source stops
  // the work the same way (stop_message; "" says "stopped").
  std::stop_token stop;
  std::string stop_message;

  // @name Geometry: the most triangles one solid made during evaluation (a
  // boolean's result) may have; check_triangles() throws Error(Limit) past
  // it, appending triangles_hint ("raise it with --max-triangles") if given.
  std::size_t max_triangles = std::numeric_limits<std::size_t>::max();
  std::string triangles_hint;

  // @name Memory: the most bytes of placed meshes one evaluation may make
  // (the copies of its leaves a boolean places before it combines them);
  // counted before any is made, so a union too big to hold fails at once.
  // check_geometry() throws Error(Limit) past it, appending geometry_hint.
  std::size_t max_geometry = std::numeric_limits<std::size_t>::max();
  std::string geometry_hint;

  // @name Which exact boolean engine evaluates 3D booleans (csg.h): Versor's
  // plane-based engine, or CGAL's corefinement (the oracle it is tested
  // against, and where the plane engine falls back for what it refuses).
  enum class Engine { Plane, Cgal };
  Engine engine = Engine::Plane;

  // @name Notes for people (the front end prints them, one line each): what
  // the kernel did differently from what was asked, such as a fallback.
  // Called from any thread; empty: notes are dropped.
  std::function<void(const std::string&)> notes;
  void note(const std::string& line) const {
    if (notes) notes(line);
  }

  // @name Progress for people: called as an exact boolean starts (done
  // false) and as it ends (done true), with what it is ("union of 3
  // shapes"). Called from any thread; empty: nothing is reported.
  std::function<void(const std::string& what, bool done)> progress;
  void report(const std::string& what, bool done) const {
    if (progress) progress(what, done);
  }

  // A budget whose deadline is `seconds` from now.
  static Budget seconds_from_now(double seconds, std::string message = {});

  // Throws Error(Limit) when a stop was requested or the deadline has
  // passed. Cheap enough to call every few thousand elementary steps.
  void check() const;
  // Throws Error(Limit) "triangle limit of M reached: <what> has N
  // triangles" when `triangles` is above max_triangles.
  void check_triangles(std::size_t triangles, const std::string& what) const;
  // Throws Error(Limit) "geometry memory limit of M MiB reached: <what>
  // needs N MiB" when `bytes` is above max_geometry.
  void check_geometry(std::size_t bytes, const std::string& what) const;
};

}  // namespace versor
