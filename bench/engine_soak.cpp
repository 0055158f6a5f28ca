// The soak of the plane engine against CGAL's corefinement: as many random
// cases of tests/engine_cases.h as asked (the test suite runs a fixed 2,000),
// each compared as the differential test compares them. Every disagreement is
// printed as a Lua script that reproduces it (run it with --engine plane and
// --engine cgal). Not a test: it runs as long as it is told to.
//   build/bin/versor_engine_soak [CASES=100000] [FIRST_SEED=1000000]
// Exit status: 0 when every case agreed, 1 otherwise.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine_compare.h"

int main(int argc, char** argv) {
  const long cases = argc > 1 ? std::atol(argv[1]) : 100000;
  const long first = argc > 2 ? std::atol(argv[2]) : 1000000;
  if (cases <= 0 || first < 0) {
    std::fprintf(stderr, "usage: versor_engine_soak [CASES > 0] [FIRST_SEED >= 0]\n");
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  long skipped = 0, failed = 0;
  for (long i = 0; i < cases; ++i) {
    const auto seed = static_cast<std::uint64_t>(first + i);
    versor::test::CaseMaker maker(seed);
    const versor::test::EngineCase c = maker.make();
    bool skip = false;
    const std::string d = versor::test::diff::disagreement(c, &skip);
    skipped += skip;
    if (!d.empty()) {
      ++failed;
      std::printf("-- seed %llu (%s): %s\n%s\n", static_cast<unsigned long long>(seed),
                  c.family.c_str(), d.c_str(), c.lua().c_str());
      std::fflush(stdout);
    }
    if ((i + 1) % 1000 == 0 || i + 1 == cases) {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr,
                   "soak: %ld cases, %ld disagreements, %ld skipped (neither valid), %.0f s\n",
                   i + 1, failed, skipped, s);
    }
  }
  return failed ? 1 : 0;
}
