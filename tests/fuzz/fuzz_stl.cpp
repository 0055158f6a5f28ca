// libFuzzer entry point for read_stl (see standalone_main.cpp for how to run it).
#include <versor/io.h>

#include <cstddef>
#include <cstdint>

#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return versor::fuzz::run(
      data, size, "fuzz.stl",
      [](std::istream& in, const char* name, const versor::ReadLimits& limits) {
        return versor::read_stl(in, name, limits);
      });
}
