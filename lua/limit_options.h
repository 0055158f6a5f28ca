// The command-line flags of run_script's limits, shared by `versor` and
// `versor test`, so that the flag a limit's message names exists in both.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "script.h"

namespace versor::lua {

class LimitOptions {
 public:
  // Adds the "limits" option group to `app`: --max-instructions,
  // --max-memory (MiB), --max-seconds, --max-triangles, --max-depth,
  // --max-print (MiB), --max-geometry (MiB), each
  // defaulting to the value in `limits`; and --engine.
  LimitOptions(CLI::App& app, Limits& limits);
  LimitOptions(const LimitOptions&) = delete;  // CLI11 holds the address of memory_mib_
  LimitOptions& operator=(const LimitOptions&) = delete;

  // After parsing: --max-memory, --max-print and --max-geometry from MiB, and --engine, into
  // `limits`.
  void apply() const;

 private:
  Limits& limits_;
  double memory_mib_;
  double print_mib_;
  double geometry_mib_;
  std::string engine_ = "plane";
};

}  // namespace versor::lua
