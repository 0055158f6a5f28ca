// A stand-in for libFuzzer's main(): runs LLVMFuzzerTestOneInput once on every
// file named on the command line, or on every file in a named folder (sorted,
// not recursive). CTest runs each fuzz target this way over its committed
// corpus (tests/CMakeLists.txt lists which folders), so the entry points are
// exercised on every build, with any compiler, by a fixed amount of work.
//
// The real fuzzer (Clang, libFuzzer with AddressSanitizer and UBSan; Debian:
// apt-get install clang):
//
//   export CXX=clang++ CC=clang
//   cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVERSOR_FUZZ=ON
//   cmake --build build-fuzz -j2 --target fuzz_stl fuzz_off fuzz_obj fuzz_3mf
//   cmake --build build-fuzz -j2 --target fuzz_3mf_xml fuzz_svg fuzz_dxf
//   bench/fuzz.sh 600    # each target for ten minutes, from its corpus
//
// or one by hand, on a scratch copy of its corpus (libFuzzer writes new
// inputs into its first folder):
//
//   mkdir -p /tmp/corpus-stl && cp tests/data/good/*.stl tests/data/broken/*.stl /tmp/corpus-stl
//   build-fuzz/bin/fuzz_stl /tmp/corpus-stl -max_total_time=60 -max_len=4096
//
// A crash is saved as crash-<sha1>; replay it with `build-fuzz/bin/fuzz_stl
// crash-<sha1>` or with this driver, and add it to tests/fuzz/corpus/<target>
// once fixed.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

bool run_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path.string().c_str());
    return false;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  // A copy in a buffer of exactly the input's size, as libFuzzer passes it, so
  // AddressSanitizer catches a read one past the end.
  std::vector<std::uint8_t> exact(bytes.begin(), bytes.end());
  LLVMFuzzerTestOneInput(exact.empty() ? nullptr : exact.data(), exact.size());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t runs = 0;
  bool ok = true;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path arg = argv[i];
    std::error_code ec;
    if (std::filesystem::is_directory(arg, ec)) {
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::directory_iterator(arg, ec)) {
        if (entry.is_regular_file()) files.push_back(entry.path());
      }
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        ok = run_file(f) && ok;
        ++runs;
      }
    } else {
      ok = run_file(arg) && ok;
      ++runs;
    }
  }
  std::printf("ran %zu inputs\n", runs);
  if (runs == 0) std::fprintf(stderr, "no inputs: name files or folders\n");
  return ok && runs > 0 ? 0 : 1;
}
