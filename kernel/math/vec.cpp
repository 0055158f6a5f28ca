#include <versor/vec.h>

#include <cstdio>

namespace versor {

double round_to_float(double v) {
  volatile float f = static_cast<float>(v);  // the store forces the rounding
  return f;
}

std::string format_number(double v) {
  if (v == 0) v = 0;  // -0 prints as 0
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  std::string s = buf;
  return s == "-0" ? "0" : s;
}

std::string to_string(Vec3 v) {
  return "(" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + ")";
}

}  // namespace versor
