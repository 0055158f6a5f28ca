// libFuzzer entry point for read_3mf's model XML: the input is the text of
// 3D/3dmodel.model, packed into a valid 3MF package (io_detail::package_3mf)
// before read_3mf reads it, so the fuzzer works on the XML (objects,
// components, build items, resources) rather than on zip bytes. Its corpus
// is tests/fuzz/corpus/3mf_xml (see standalone_main.cpp for how to run it).
#include <versor/io.h>
#include <versor/mesh.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "io/io_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string package =
      versor::io_detail::package_3mf(std::string(reinterpret_cast<const char*>(data), size));
  return versor::fuzz::run(
      reinterpret_cast<const std::uint8_t*>(package.data()), package.size(), "fuzz.3mf",
      [](std::istream& in, const char* name, const versor::ReadLimits& limits) {
        versor::Mesh all;
        for (const versor::Part& p : versor::read_3mf(in, name, limits)) append(all, p.mesh);
        return all;
      });
}
