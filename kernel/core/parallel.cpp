// The shared thread pool (versor/parallel.h). Open loops stand in a list,
// newest last; a worker takes the newest that still accepts helpers and
// claims its indices one at a time until none is left.
#include <versor/parallel.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace versor {
namespace {

struct Loop {
  Loop(std::size_t count, const std::function<void(std::size_t)>& f, const Budget& b,
       std::size_t helper_cap)
      : n(count), task(&f), budget(&b), helpers_allowed(helper_cap), errors(count) {}

  // Claims and runs one index; false when every index is claimed. The task
  // and the budget belong to the caller, who waits for every claimed index
  // to finish before it returns, so they are only touched for a claim.
  bool run_one() {
    const std::size_t i = next.fetch_add(1);
    if (i >= n) return false;
    // Indices after a failed one are skipped: the loop fails anyway, and
    // when memory runs out, 200,000 tasks each keeping its own bad_alloc
    // used up the runtime's emergency room for exceptions (std::terminate).
    // Indices are claimed in order, so every one before the first failure
    // still runs, and the error rethrown is the lowest index's, as before.
    if (i < first_failed.load()) {
      try {
        budget->check();
        (*task)(i);
      } catch (...) {
        errors[i] = std::current_exception();
        std::size_t seen = first_failed.load();
        while (i < seen && !first_failed.compare_exchange_weak(seen, i)) {
        }
      }
    }
    if (finished.fetch_add(1) + 1 == n) {
      const std::lock_guard lock(mutex);
      done.notify_all();
    }
    return true;
  }
  bool claimed() const { return next.load() >= n; }

  const std::size_t n;
  const std::function<void(std::size_t)>* task;
  const Budget* budget;
  const std::size_t helpers_allowed;
  std::size_t helpers = 0;  // under the pool's mutex
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> finished{0};
  std::atomic<std::size_t> first_failed{SIZE_MAX};
  std::vector<std::exception_ptr> errors;  // slot i written by the one thread that ran i
  std::mutex mutex;
  std::condition_variable done;
};

class Pool {
 public:
  Pool() {
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    for (std::size_t k = 1; k < cores; ++k) workers_.emplace_back([this] { work(); });
  }
  ~Pool() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    workers_.clear();  // joins
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  std::size_t threads() const { return workers_.size() + 1; }

  void open(const std::shared_ptr<Loop>& loop) {
    {
      const std::lock_guard lock(mutex_);
      loops_.push_back(loop);
    }
    wake_.notify_all();
  }
  void close(const std::shared_ptr<Loop>& loop) {
    const std::lock_guard lock(mutex_);
    std::erase(loops_, loop);
  }

 private:
  void work() {
    for (;;) {
      std::shared_ptr<Loop> loop;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stopping_ || !loops_.empty(); });
        if (stopping_) return;
        loop = loops_.back();
        // A loop with all its indices claimed, or all the helpers it
        // takes, is left to the threads already on it.
        if (loop->claimed() || ++loop->helpers >= loop->helpers_allowed) loops_.pop_back();
        if (loop->claimed()) continue;
      }
      while (loop->run_one()) {
      }
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::shared_ptr<Loop>> loops_;  // open loops, newest last
  bool stopping_ = false;
  std::vector<std::jthread> workers_;  // last: joined first, while the rest still exists
};

Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace

std::size_t pool_threads() {
  return pool().threads();
}

void parallel_for(std::size_t n, const std::function<void(std::size_t)>& task, const Budget& budget,
                  std::size_t max_threads) {
  if (n == 0) return;
  Pool& p = pool();
  const std::size_t threads = std::min({n, max_threads ? max_threads : p.threads(), p.threads()});
  auto loop = std::make_shared<Loop>(n, task, budget, threads - 1);
  if (threads > 1) p.open(loop);
  while (loop->run_one()) {
  }
  if (threads > 1) {
    p.close(loop);
    std::unique_lock lock(loop->mutex);
    loop->done.wait(lock, [&] { return loop->finished.load() == n; });
  }
  for (const std::exception_ptr& e : loop->errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace versor
