#include <versor/timings.h>

#include <cstdio>
#include <mutex>

namespace versor {
namespace {

std::mutex& lock() {
  static std::mutex m;
  return m;
}
StageTotals& totals() {
  static StageTotals t;
  return t;
}

std::string ms(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ms", v);
  return buf;
}

double mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += v[i];
  return to > from ? s / static_cast<double>(to - from) : 0;
}

}  // namespace

StageTimer::~StageTimer() {
  const double t =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  const std::lock_guard<std::mutex> g(lock());
  StageTotals& s = totals();
  const auto i = static_cast<std::size_t>(stage_);
  s.ms[i] += t;
  ++s.count[i];
  if (stage_ == Stage::Boolean) s.booleans.push_back(t);
}

StageTotals stage_totals() {
  const std::lock_guard<std::mutex> g(lock());
  return totals();
}

void reset_stage_totals() {
  const std::lock_guard<std::mutex> g(lock());
  totals() = {};
}

std::string describe(const StageTotals& t) {
  static const char* const names[kStages] = {"booleans", "meshes", "checks", "writing"};
  std::string out;
  for (std::size_t i = 0; i < kStages; ++i) {
    if (!out.empty()) out += ", ";
    out += std::string(names[i]) + " " + ms(t.ms[i]) + " (" + std::to_string(t.count[i]);
    if (i == static_cast<std::size_t>(Stage::Boolean) && t.booleans.size() >= 20) {
      const std::size_t n = t.booleans.size();
      out += "; first 10 " + ms(mean(t.booleans, 0, 10)) + " each, last 10 " +
             ms(mean(t.booleans, n - 10, n)) + " each";
    }
    out += ")";
  }
  return out;
}

}  // namespace versor
