// One pool of threads for all the parallel work of a process: the kernel's
// (independent operands of a boolean, the pairs of one level of a planned
// union) and a front end's (versor test runs its scripts on it).
//
// The pool is made on first use with one thread a core, the calling thread
// counted. Loops nest: a task may call parallel_for again, and no thread is
// ever started for it; idle workers help the newest loop first, and a loop's
// caller works on its own loop, so the process never runs more threads than
// cores plus the threads that call in, and never waits on work no thread
// can take up.
//
// Hazard: a task runs on any thread. It must not touch what belongs to the
// caller's thread (a Lua state, thread-local data).
#pragma once

#include <cstddef>
#include <functional>

#include <versor/budget.h>

namespace versor {

// The threads parallel_for can use, the caller included (at least 1).
std::size_t pool_threads();

// Calls task(i) for every i in [0, n), on the calling thread and idle
// workers (at most `max_threads` threads in all; 0: as many as there are),
// and returns when all calls are done. budget.check() runs before each
// task, so a passed deadline stops the tasks not yet begun. If tasks throw,
// the exception of the lowest i is rethrown once all are done (the one a
// serial loop would report first).
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& task, const Budget& budget,
                  std::size_t max_threads = 0);

}  // namespace versor
