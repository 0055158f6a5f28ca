// Motion between transform records: the "continuous" half of the origin
// paper's transformations. A record moves from a to b as
//
//   translation and center  linearly,
//   scale                   geometrically (log-linear: halfway between 1 and 4 is 2),
//   rotation                by slerp on the shortest arc (q and -q are one rotation),
//
// exactly a at t = 0 and exactly b at t = 1. Keyframes chain such moves; with
// smooth = true the rotation follows a squad curve whose inner control points
// are chosen for the keys' actual spacing, and translation and log-scale
// follow cubic Hermite curves with centred-difference tangents, so the motion
// has a continuous velocity (C1) through every key, even with unequal gaps.
#pragma once

#include <vector>

#include <versor/quaternion.h>
#include <versor/transform.h>

namespace versor {

// The record a fraction t of the way from a to b. t outside [0, 1]
// extrapolates along the same curves; t must be finite.
Transform lerp(const Transform& a, const Transform& b, double t);

// @name Unit-quaternion exponential and logarithm (rotation vectors of half
// the angle): exp(log(q)) = q for w >= 0; stable near the identity.
Vec3 quat_log(const Quat& q);
Quat quat_exp(Vec3 v);

struct Keyframe {
  double t = 0;
  Transform record;
};

class Keyframes {
 public:
  // At least one key, times finite and strictly increasing; throws
  // Error(InvalidArgument) naming the first bad key (1-based).
  explicit Keyframes(std::vector<Keyframe> keys, bool smooth = false);

  // The record at time t: the first key's before it, the last key's after
  // it, the keys' own records at their times (exactly).
  Transform at(double t) const;

  const std::vector<Keyframe>& keys() const { return keys_; }
  bool smooth() const { return smooth_; }

 private:
  std::vector<Keyframe> keys_;
  bool smooth_;
  std::vector<Quat> q_;     // rotations, each on the hemisphere of the one before
  std::vector<Quat> s_;     // squad inner control points (smooth)
  std::vector<Vec3> dt_;    // translation tangents per unit time (smooth)
  std::vector<Vec3> dlog_;  // log-scale tangents per unit time (smooth)
};

}  // namespace versor
