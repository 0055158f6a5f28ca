#include <versor/budget.h>
#include <versor/error.h>

#include <cstdio>

namespace versor {

Budget Budget::seconds_from_now(double seconds, std::string message) {
  Budget b;
  const auto span = std::chrono::duration<double>(seconds);
  // Far beyond any run (and beyond what the clock can add): no deadline.
  if (span < std::chrono::hours(24 * 365 * 100))
    b.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(span);
  b.deadline_message = std::move(message);
  return b;
}

void Budget::check() const {
  if (stop.stop_requested())
    fail(ErrorCode::Limit, stop_message.empty() ? "stopped" : stop_message);
  if (deadline != Clock::time_point::max() && Clock::now() > deadline) {
    fail(ErrorCode::Limit, deadline_message.empty() ? "time limit reached" : deadline_message);
  }
}

void Budget::check_triangles(std::size_t triangles, const std::string& what) const {
  if (triangles <= max_triangles) return;
  fail(ErrorCode::Limit, "triangle limit of " + std::to_string(max_triangles) + " reached: " +
                             what + " has " + std::to_string(triangles) + " triangles" +
                             (triangles_hint.empty() ? "" : " (" + triangles_hint + ")"));
}

void Budget::check_geometry(std::size_t bytes, const std::string& what) const {
  if (bytes <= max_geometry) return;
  auto mib = [](std::size_t b) {
    char text[32];
    const double m = static_cast<double>(b) / (1 << 20);
    std::snprintf(text, sizeof text, m >= 100 ? "%.0f" : "%.3g", m);
    return std::string(text);
  };
  fail(ErrorCode::Limit, "geometry memory limit of " + mib(max_geometry) + " MiB reached: " + what +
                             " needs " + mib(bytes) + " MiB" +
                             (geometry_hint.empty() ? "" : " (" + geometry_hint + ")"));
}

}  // namespace versor
