#include <versor/context.h>
#include <versor/error.h>

namespace versor {

EvalContext& context() {
  thread_local EvalContext c;
  return c;
}

std::string current_site() {
  const EvalContext& c = context();
  return c.site_fn ? c.site_fn(c.site_arg) : std::string();
}

void poll() {
  const EvalContext& c = context();
  if (c.deadline != std::chrono::steady_clock::time_point::max() &&
      std::chrono::steady_clock::now() > c.deadline) {
    fail(ErrorCode::Limit, c.limit_message.empty() ? "time limit reached" : c.limit_message);
  }
}

}  // namespace versor
