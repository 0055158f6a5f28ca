// libFuzzer entry point for parse_dxf (see standalone_main.cpp for how to run it).
#include <versor/outline.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return versor::fuzz::run_outline(data, size, "fuzz.dxf", [](const std::string& text) {
    return std::vector<versor::Polygon2>{versor::parse_dxf(text, {}, "fuzz.dxf")};
  });
}
