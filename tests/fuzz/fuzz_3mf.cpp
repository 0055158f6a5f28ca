// libFuzzer entry point for read_3mf (see standalone_main.cpp for how to run
// it; its corpus is tests/data/3mf). The parts come back merged into one
// mesh for the common checks.
#include <versor/io.h>

#include <cstddef>
#include <cstdint>

#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return versor::fuzz::run(
      data, size, "fuzz.3mf",
      [](std::istream& in, const char* name, const versor::ReadLimits& limits) {
        versor::Mesh all;
        for (const versor::Part& p : versor::read_3mf(in, name, limits)) {
          const auto base = static_cast<std::uint32_t>(all.vertices.size());
          all.vertices.insert(all.vertices.end(), p.mesh.vertices.begin(), p.mesh.vertices.end());
          for (const versor::Triangle& t : p.mesh.triangles) {
            all.triangles.push_back({base + t[0], base + t[1], base + t[2]});
          }
        }
        return all;
      });
}
