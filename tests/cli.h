// Runs the `versor` command in-process, through the entry point main() uses.
#pragma once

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

}  // namespace versor::test
