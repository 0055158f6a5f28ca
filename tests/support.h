// Shared helpers for the tests: seeded random values and reference math that
// does not go through the code under test.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include <versor/matrix.h>
#include <versor/vec.h>

namespace versor::test {

class Random {
 public:
  explicit Random(std::uint64_t seed = 20011212) : gen_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen_);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
  Vec3 point(double extent = 10) {
    return {uniform(-extent, extent), uniform(-extent, extent), uniform(-extent, extent)};
  }
  Vec3 unit() {  // uniform on the sphere, by rejection
    for (;;) {
      const Vec3 v = point(1);
      const double n = norm(v);
      if (n > 0.1 && n <= 1) return v / n;
    }
  }
  double angle() { return uniform(-360, 360); }

 private:
  std::mt19937_64 gen_;
};

inline double radians(double degrees) {
  return degrees * std::numbers::pi / 180;
}

// Rodrigues' formula: the rotation matrix by `degrees` about unit axis k,
// built from sines and cosines directly (no quaternion involved).
inline Mat4 rodrigues(Vec3 k, double degrees) {
  k = k / norm(k);
  const double a = radians(degrees), c = std::cos(a), s = std::sin(a), t = 1 - c;
  Mat4 m;
  m.m[0][0] = c + k.x * k.x * t;
  m.m[0][1] = k.x * k.y * t - k.z * s;
  m.m[0][2] = k.x * k.z * t + k.y * s;
  m.m[1][0] = k.y * k.x * t + k.z * s;
  m.m[1][1] = c + k.y * k.y * t;
  m.m[1][2] = k.y * k.z * t - k.x * s;
  m.m[2][0] = k.z * k.x * t - k.y * s;
  m.m[2][1] = k.z * k.y * t + k.x * s;
  m.m[2][2] = c + k.z * k.z * t;
  return m;
}

// The point rotated by Rodrigues' vector form: p cos + (k × p) sin + k (k·p)(1 - cos).
inline Vec3 rodrigues_point(Vec3 k, double degrees, Vec3 p) {
  k = k / norm(k);
  const double a = radians(degrees), c = std::cos(a), s = std::sin(a);
  return c * p + s * cross(k, p) + (dot(k, p) * (1 - c)) * k;
}

inline Mat4 translation(Vec3 t) {
  Mat4 m;
  for (int i = 0; i < 3; ++i) m.m[i][3] = t[i];
  return m;
}

inline Mat4 scaling(Vec3 s) {
  Mat4 m;
  for (int i = 0; i < 3; ++i) m.m[i][i] = s[i];
  return m;
}

// The record's matrix T(t) T(c) R S T(-c), from the independent pieces above.
inline Mat4 record_matrix(Vec3 t, Vec3 s, Vec3 axis, double degrees, Vec3 c) {
  return translation(t) * translation(c) * rodrigues(axis, degrees) * scaling(s) * translation(-c);
}

inline ::testing::AssertionResult near(Vec3 a, Vec3 b, double tol) {
  if (norm(a - b) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << to_string(a) << " vs " << to_string(b) << " differ by " << norm(a - b) << " > " << tol;
}

inline ::testing::AssertionResult near(const Mat4& a, const Mat4& b, double tol) {
  const double d = max_abs_difference(a, b);
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << to_string(a) << "\nvs\n"
                                       << to_string(b) << "\ndiffer by " << d << " > " << tol;
}

// A fresh, empty folder for one test, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("versor-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace versor::test
