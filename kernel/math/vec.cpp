#include <versor/error.h>
#include <versor/vec.h>

#include <charconv>

namespace versor {

double round_to_float(double v) {
  volatile float f = static_cast<float>(v);  // the store forces the rounding
  return f;
}

void vec3_index_error(int i) {
  fail(ErrorCode::InvalidArgument, "a Vec3 has components 0, 1 and 2, not " + std::to_string(i));
}

std::string format_number(double v) {
  if (v == 0) v = 0;  // -0 prints as 0
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  std::string s(buf, r.ptr);
  return s == "-0" ? "0" : s;
}

std::string to_string(Vec3 v) {
  return "(" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + ")";
}

}  // namespace versor
