// The shared thread pool (versor/parallel.h): every index runs once, nested
// loops start no threads and cannot starve, the lowest failing index is the
// one reported, and the budget stops tasks not yet begun.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <versor/error.h>
#include <versor/parallel.h>

namespace versor {
namespace {

TEST(Parallel, EveryIndexRunsOnce) {
  std::vector<std::atomic<int>> runs(1000);
  parallel_for(
      runs.size(), [&](std::size_t i) { ++runs[i]; }, Budget{});
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
  parallel_for(
      0, [](std::size_t) { FAIL(); }, Budget{});
}

TEST(Parallel, NestedLoopsUseThePoolsThreadsOnly) {
  std::mutex mutex;
  std::set<std::thread::id> threads;
  std::atomic<int> leaves{0};
  // Three levels, each wider than the pool: a pool that started threads per
  // loop, or waited on work nobody takes, would show here.
  parallel_for(
      8,
      [&](std::size_t) {
        parallel_for(
            8,
            [&](std::size_t) {
              parallel_for(
                  8,
                  [&](std::size_t) {
                    {
                      const std::lock_guard lock(mutex);
                      threads.insert(std::this_thread::get_id());
                    }
                    ++leaves;
                  },
                  Budget{});
            },
            Budget{});
      },
      Budget{});
  EXPECT_EQ(leaves.load(), 512);
  EXPECT_LE(threads.size(), pool_threads());
}

TEST(Parallel, MaxThreadsCapsOneLoop) {
  std::mutex mutex;
  std::set<std::thread::id> threads;
  parallel_for(
      64,
      [&](std::size_t) {
        const std::lock_guard lock(mutex);
        threads.insert(std::this_thread::get_id());
      },
      Budget{}, 1);
  EXPECT_EQ(threads.size(), 1u);
  EXPECT_EQ(*threads.begin(), std::this_thread::get_id());
}

TEST(Parallel, LowestFailingIndexIsRethrownAndLaterOnesAreSkipped) {
  std::atomic<int> ran{0};
  std::vector<std::atomic<char>> done(100);
  try {
    parallel_for(
        100,
        [&](std::size_t i) {
          ++ran;
          done[i] = 1;
          if (i == 17 || i == 60) throw std::runtime_error("task " + std::to_string(i));
        },
        Budget{});
    FAIL() << "nothing thrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 17");
  }
  for (std::size_t i = 0; i <= 17; ++i) EXPECT_TRUE(done[i]) << i;  // every index before it ran
  EXPECT_LE(ran.load(), 100);
}

// When every task fails (memory running out in each), each thread runs one
// and the rest are skipped: 200,000 stored bad_allocs had exhausted the
// runtime's emergency room for exceptions and ended in std::terminate.
TEST(Parallel, WhenEveryTaskFailsEachThreadRunsOne) {
  std::atomic<int> ran{0};
  try {
    parallel_for(
        200000,
        [&](std::size_t i) {
          ++ran;
          throw std::runtime_error("task " + std::to_string(i));
        },
        Budget{});
    FAIL() << "nothing thrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 0");
  }
  EXPECT_GE(ran.load(), 1);
  EXPECT_LE(static_cast<std::size_t>(ran.load()), pool_threads());
}

TEST(Parallel, PassedDeadlineSkipsEveryTask) {
  std::atomic<int> ran{0};
  const Budget late = Budget::seconds_from_now(-1, "late");
  try {
    parallel_for(
        10, [&](std::size_t) { ++ran; }, late);
    FAIL() << "nothing thrown";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Limit);
    EXPECT_STREQ(e.what(), "late");
  }
  EXPECT_EQ(ran.load(), 0);
}

}  // namespace
}  // namespace versor
