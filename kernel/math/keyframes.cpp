#include <versor/error.h>
#include <versor/keyframes.h>

#include <cmath>
#include <string>

namespace versor {
namespace {

Quat negated(const Quat& q) {
  return {-q.w, -q.x, -q.y, -q.z};
}

double dot4(const Quat& a, const Quat& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

Vec3 log_scale(Vec3 s) {
  return {std::log(s.x), std::log(s.y), std::log(s.z)};
}

Vec3 exp_scale(Vec3 l) {
  return {std::exp(l.x), std::exp(l.y), std::exp(l.z)};
}

// a · exp(u · log(a⁻¹ b)): the great arc from a through b, without choosing
// a hemisphere (squad's inner blend needs the arc as given).
Quat arc(const Quat& a, const Quat& b, double u) {
  return compose(a, quat_exp(u * quat_log(compose(a.conjugate(), b))));
}

// Cubic Hermite on [0, 1] with end tangents already scaled to the interval.
Vec3 hermite(Vec3 p0, Vec3 m0, Vec3 p1, Vec3 m1, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 +
         (u3 - u2) * m1;
}

// Tangents per unit time of values v at times t: centred differences over
// the two neighbouring gaps, one-sided at the ends.
std::vector<Vec3> tangents(const std::vector<Keyframe>& k, const std::vector<Vec3>& v) {
  const std::size_t n = v.size();
  std::vector<Vec3> m(n);
  if (n < 2) return m;
  m[0] = (v[1] - v[0]) / (k[1].t - k[0].t);
  m[n - 1] = (v[n - 1] - v[n - 2]) / (k[n - 1].t - k[n - 2].t);
  for (std::size_t i = 1; i + 1 < n; ++i) m[i] = (v[i + 1] - v[i - 1]) / (k[i + 1].t - k[i - 1].t);
  return m;
}

}  // namespace

Vec3 quat_log(const Quat& q) {
  const Vec3 v = q.vector();
  const double n = norm(v);
  if (!(n > 0)) return {};
  return (std::atan2(n, q.w) / n) * v;
}

Quat quat_exp(Vec3 v) {
  const double n = norm(v);
  if (!(n > 0)) return {};
  const double k = std::sin(n) / n;
  return Quat{std::cos(n), k * v.x, k * v.y, k * v.z}.normalized();
}

Transform lerp(const Transform& a, const Transform& b, double t) {
  if (!std::isfinite(t)) fail(ErrorCode::InvalidArgument, "interpolation parameter is not finite");
  if (t == 0) return a;
  if (t == 1) return b;
  const Vec3 tr = a.translation() + t * (b.translation() - a.translation());
  const Vec3 c = a.center() + t * (b.center() - a.center());
  const Vec3 la = log_scale(a.scale()), lb = log_scale(b.scale());
  const Vec3 s = exp_scale(la + t * (lb - la));
  return Transform(tr, s, slerp(a.rotation(), b.rotation(), t), c);
}

Keyframes::Keyframes(std::vector<Keyframe> keys, bool smooth)
    : keys_(std::move(keys)), smooth_(smooth) {
  if (keys_.empty()) fail(ErrorCode::InvalidArgument, "keyframes needs at least one key");
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (!std::isfinite(keys_[i].t)) {
      fail(ErrorCode::InvalidArgument,
           "keyframes: key " + std::to_string(i + 1) + " has a time that is not finite");
    }
    if (i > 0 && !(keys_[i].t > keys_[i - 1].t)) {
      fail(ErrorCode::InvalidArgument,
           "keyframes: key " + std::to_string(i + 1) + " (t = " + format_number(keys_[i].t) +
               ") must come after key " + std::to_string(i) +
               " (t = " + format_number(keys_[i - 1].t) + "); times must increase");
    }
  }
  const std::size_t n = keys_.size();
  q_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    q_[i] = keys_[i].record.rotation();
    if (i > 0 && dot4(q_[i - 1], q_[i]) < 0) q_[i] = negated(q_[i]);
  }
  if (!smooth_ || n < 2) return;
  std::vector<Vec3> p(n), l(n);
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = keys_[i].record.translation();
    l[i] = log_scale(keys_[i].record.scale());
  }
  dt_ = tangents(keys_, p);
  dlog_ = tangents(keys_, l);
  // Squad: q(u) = arc(arc(q_i, q_i+1, u), arc(s_i, s_i+1, u), 2u(1 - u)).
  // Leaving key i its velocity in q_i's frame is (a + 2D)/h_i, arriving it is
  // (-b - 2D)/h_i-1, with a = log(q_i⁻¹ q_i+1), b = log(q_i⁻¹ q_i-1) and
  // s_i = q_i exp(D). Both equal V = (a - b)/(h_i-1 + h_i) when
  // D = (h_i V - a)/2 (for equal gaps the textbook -(a + b)/4). The end keys
  // keep s = q: the motion starts and ends along the first and last arcs.
  s_ = q_;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = keys_[i].t - keys_[i - 1].t, h1 = keys_[i + 1].t - keys_[i].t;
    const Quat inv = q_[i].conjugate();
    const Vec3 a = quat_log(compose(inv, q_[i + 1])), b = quat_log(compose(inv, q_[i - 1]));
    const Vec3 v = (a - b) / (h0 + h1);
    s_[i] = compose(q_[i], quat_exp(0.5 * (h1 * v - a)));
  }
}

Transform Keyframes::at(double t) const {
  if (!std::isfinite(t)) fail(ErrorCode::InvalidArgument, "keyframes: time is not finite");
  const std::size_t n = keys_.size();
  if (t <= keys_.front().t) return keys_.front().record;
  if (t >= keys_.back().t) return keys_.back().record;
  std::size_t i = 0;
  while (i + 2 < n && t >= keys_[i + 1].t) ++i;
  const Keyframe &k0 = keys_[i], &k1 = keys_[i + 1];
  if (t == k0.t) return k0.record;
  const double h = k1.t - k0.t, u = (t - k0.t) / h;
  if (!smooth_) return lerp(k0.record, k1.record, u);
  const Vec3 tr =
      hermite(k0.record.translation(), h * dt_[i], k1.record.translation(), h * dt_[i + 1], u);
  const Vec3 s = exp_scale(hermite(log_scale(k0.record.scale()), h * dlog_[i],
                                   log_scale(k1.record.scale()), h * dlog_[i + 1], u));
  const Vec3 c = k0.record.center() + u * (k1.record.center() - k0.record.center());
  const Quat q =
      arc(arc(q_[i], q_[i + 1], u), arc(s_[i], s_[i + 1], u), 2 * u * (1 - u)).normalized();
  return Transform(tr, s, q, c);
}

}  // namespace versor
