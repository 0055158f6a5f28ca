// Independent work on both cores (private to the kernel).
//
// Safe for exact solids: Epeck objects may be shared between threads since
// CGAL 5.4 when the rational type is GMPXX's mpq_class (the build defines
// CGAL_USE_GMPXX): reference counts are atomic and a lazy value is made
// exact under std::call_once. Each task writes only its own result slot.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

#include <versor/context.h>

namespace versor {

// Calls task(i) for i in [0, n) on up to one thread a core, and returns when
// all are done. If tasks throw, the exception of the lowest i is rethrown
// (the same one a serial loop would report first).
// Helpers inherit the caller's deadline (so a time limit stops them too) but
// not its site provider, which belongs to the caller's thread; each task
// polls the deadline before it starts.
template <class Task>
void parallel_for(std::size_t n, Task task) {
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::min(n, cores);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  EvalContext inherited;
  inherited.deadline = context().deadline;
  inherited.limit_message = context().limit_message;
  auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        poll();
        task(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  {
    std::vector<std::jthread> helpers;
    for (std::size_t k = 1; k < workers; ++k) {
      helpers.emplace_back([&] {
        const ContextScope scope(inherited);
        work();
      });
    }
    work();
  }  // joined
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace versor
