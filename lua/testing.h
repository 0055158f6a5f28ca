// What expect() and tolerance{} leave for `versor test`: the state of one
// script run, carried out of run_script in ScriptResult::testing.
#pragma once

#include <cstddef>
#include <optional>

#include <versor/regress.h>

namespace versor::lua {

struct ScriptTesting {
  std::optional<Tolerance>
      tolerance;                 // set by tolerance{...}: the defaults with those keys changed
  std::size_t expectations = 0;  // expect() checks that held
};

}  // namespace versor::lua
