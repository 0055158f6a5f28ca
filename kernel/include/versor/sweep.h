// Sweeps of a planar profile along a path in space, and helices as paths.
//
// At every point of the path the profile sits in a frame: a transform record
// whose translation is the point and whose rotation (a unit quaternion) takes
// the profile's x and y axes onto the frame's normal N and binormal B and its
// z axis onto the path's tangent T (N × B = T). Frames come in three kinds:
//
//   Rmf     rotation-minimising frames by the double-reflection method of
//           Wang, Jüttler, Zheng and Liu, "Computation of rotation minimizing
//           frames" (ACM TOG 27(1), 2008): no twist about the tangent beyond
//           what the path's shape forces (none on a planar path);
//   Frenet  N toward the centre of curvature (turns over at inflections; on
//           straight stretches the last N is carried on);
//   Fixed   N is the first frame's N projected into each normal plane.
//
// The first N is world x projected into the first normal plane (world y
// when the path starts along x), so a sweep along +z from the origin
// is linear_extrude's solid. On a closed path the rotation-minimising
// frames come back turned about the tangent; that closing angle is spread
// along the path by arc length, so the tube closes without a seam.
#pragma once

#include <vector>

#include <versor/geometry.h>
#include <versor/mesh.h>
#include <versor/polygon.h>
#include <versor/transform.h>

namespace versor {

enum class FrameKind { Rmf, Frenet, Fixed };

// The frame at every path point. Throws Error(InvalidArgument) for fewer than
// 2 points (3 when closed), a non-finite point, two consecutive points that
// coincide (a zero-length segment, named by its points, 1-based) or a path
// that turns straight back on itself. A closed path's last point may repeat
// its first; it is dropped.
std::vector<Transform> sweep_frames(std::vector<Vec3> path, FrameKind kind, bool closed);

struct Sweep {
  FrameKind frames = FrameKind::Rmf;
  double twist = 0;  // degrees from start to end; positive turns clockwise seen along the path
                     // (as linear_extrude); on a closed path a whole number of turns
  Vec2 scale{1, 1};  // the profile's size at the end relative to the start, > 0; 1 when closed
  bool closed = false;
};

// The profile (any region: holes allowed) swept along the path: a closed,
// outward 2-manifold with caps at the ends of an open path. Twist and scale
// grow linearly with arc length. Throws Error(Geometry) when the tube meets
// itself (the path bends tighter than the profile or crosses itself),
// naming a place. The budget is checked while the profile is triangulated
// and the tube is checked (Error(Limit)).
Mesh sweep(const Polygon2& profile, const std::vector<Vec3>& path, const Sweep& options,
           const Budget& budget = {});

struct Helix {
  double r = 1;
  double pitch = 1;       // rise per turn, > 0
  double turns = 1;       // > 0
  bool left = false;      // a left-hand helix turns clockwise seen from +z as it rises
  Resolution resolution;  // segments per turn, as a circle of radius r
};
// Points from (r, 0, 0) up to height pitch·turns, counter-clockwise seen from
// +z as z grows (right-handed) unless left. Throws Error(InvalidArgument) for
// r, pitch or turns not positive and finite.
std::vector<Vec3> helix_points(const Helix& h);

}  // namespace versor
