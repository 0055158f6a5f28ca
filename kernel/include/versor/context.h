// The per-thread evaluation context: where the nodes being made now come
// from (for messages about geometry evaluated later), and when long work must
// stop (the time limit of an untrusted script).
//
// A front end (the Lua layer) installs a site provider and a deadline for the
// thread it runs a script on; kernel code calls poll() in its long loops.
// Threads start with an empty context: no sites, no deadline.
#pragma once

#include <chrono>
#include <string>

namespace versor {

struct EvalContext {
  // Returns a short "file.lua:12" for the code running now ("" if unknown).
  using SiteFn = std::string (*)(void* arg);
  SiteFn site_fn = nullptr;
  void* site_arg = nullptr;

  // poll() throws Error(Limit, limit_message) once the clock passes this.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  std::string limit_message;
};

EvalContext& context();  // this thread's

// "" when no provider is installed.
std::string current_site();

// Throws Error(Limit) when this thread's deadline has passed. Cheap enough
// to call every few thousand elementary steps.
void poll();

// Installs a context for a scope and restores the previous one after.
class ContextScope {
 public:
  explicit ContextScope(const EvalContext& c) : saved_(context()) { context() = c; }
  ~ContextScope() { context() = saved_; }
  ContextScope(const ContextScope&) = delete;
  ContextScope& operator=(const ContextScope&) = delete;

 private:
  EvalContext saved_;
};

}  // namespace versor
