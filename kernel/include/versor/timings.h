// Where a run's time went, by stage, for `versor --timings` and bench/.
//
// The kernel times its own stages as they run (booleans in either engine,
// exact solids turned into meshes, the export contract's checks, file
// writing); a front end reads the totals at the end. Timers add to
// process-wide totals from any thread; a stage that runs on several threads
// at once adds each thread's time, so totals can exceed the wall time.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace versor {

enum class Stage : int { Boolean, Mesh, Check, Write };
constexpr std::size_t kStages = 4;

struct StageTotals {
  std::array<double, kStages> ms{};          // summed milliseconds of each stage
  std::array<std::size_t, kStages> count{};  // how many times each stage ran
  std::vector<double> booleans;              // each boolean evaluation's ms, in order
};

// The totals since the start of the process (or the last reset).
StageTotals stage_totals();
void reset_stage_totals();

// One line: "booleans 540.1 ms (201; first 10 2.1 ms each, last 10 2.3 ms each),
// meshes ..., checks ..., writing ...".
std::string describe(const StageTotals& t);

// Adds the time from its construction to its destruction to a stage.
class StageTimer {
 public:
  explicit StageTimer(Stage s) : stage_(s), start_(std::chrono::steady_clock::now()) {}
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;
  ~StageTimer();

 private:
  Stage stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace versor
