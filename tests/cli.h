// Runs the `versor` command in-process, through the entry point main() uses.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "runner.h"

namespace versor::test {

struct Outcome {
  int status;
  std::string out, err;
};

inline Outcome versor_cmd(std::vector<std::string> args) {
  args.insert(args.begin(), "versor");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int status = lua::main(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

// Writes `source` as `name` in `dir` and runs versor on it with `args`.
template <class Dir>
Outcome run_source(const Dir& dir, const std::string& name, const std::string& source,
                   std::vector<std::string> args = {}) {
  std::ofstream(dir / name, std::ios::binary) << source;
  args.insert(args.begin(), (dir / name).string());
  return versor_cmd(args);
}

// A script placing n fn = 64 spheres in a row (the table t), then `last`
// (the line after the loop, line 5).
inline std::string spheres(int n, const std::string& last) {
  return "local t = {}\nfor i = 1, " + std::to_string(n) +
         " do\n  t[i] = sphere{r = 1, fn = 64}:translate(i * 3, 0, 0)\nend\n" + last;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace versor::test
