// libFuzzer entry point for read_3mf (see standalone_main.cpp for how to run
// it; its corpus is tests/data/3mf). The parts come back merged into one
// mesh for the common checks.
#include <versor/io.h>
#include <versor/mesh.h>

#include <cstddef>
#include <cstdint>

#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return versor::fuzz::run(
      data, size, "fuzz.3mf",
      [](std::istream& in, const char* name, const versor::ReadLimits& limits) {
        versor::Mesh all;
        for (const versor::Part& p : versor::read_3mf(in, name, limits)) append(all, p.mesh);
        return all;
      });
}
