// libFuzzer entry point for parse_svg (see standalone_main.cpp for how to run it).
#include <versor/outline.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return versor::fuzz::run_outline(data, size, "fuzz.svg", [](const std::string& text) {
    return versor::parse_svg(text, {}, "fuzz.svg");
  });
}
