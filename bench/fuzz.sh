#!/usr/bin/env bash
# Fuzzes each reader under libFuzzer (ASan + UBSan) for SECONDS each
# (default 600: ten minutes), one after another, at low priority. Needs the
# fuzz build (Clang; Debian: apt-get install clang):
#   CXX=clang++ CC=clang cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVERSOR_FUZZ=ON
#   cmake --build build-fuzz -j2 --target fuzz_stl fuzz_off fuzz_obj fuzz_3mf fuzz_3mf_xml fuzz_svg fuzz_dxf
# then:
#   bench/fuzz.sh [seconds] [build-dir] [target ...]   (targets: stl off obj 3mf 3mf_xml svg dxf)
# Each target starts from its committed corpus (copied into a scratch
# folder: libFuzzer adds what it finds to its first folder) and prints its
# last status line (executions, coverage). A crash stops that target and is
# kept as OUT/NAME/crash-<sha1>; replay it with build-fuzz/bin/fuzz_NAME FILE,
# fix the reader, then add the file to tests/fuzz/corpus/NAME so the corpus
# test (ctest -R fuzz) keeps it. Exit status 1 when any target crashed.
# OUT (env FUZZ_OUT, default a fresh folder under /tmp) keeps the corpora
# grown by the run; `-merge=1` into tests/fuzz/corpus/NAME adds the new
# coverage to the committed corpus.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}; shift || true
build=${1:-build-fuzz}; shift || true
build=$(cd "$build" 2>/dev/null && pwd) || { echo "bench/fuzz.sh: no build folder ${1:-build-fuzz}" >&2; exit 2; }
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(stl off obj 3mf 3mf_xml svg dxf)
out=${FUZZ_OUT:-$(mktemp -d /tmp/versor-fuzz.XXXXXX)}
data=$here/tests/data
corpus=$here/tests/fuzz/corpus
mesh="$data/good $data/broken $data/parses_but_open"
seeds_for() {  # the committed corpus of a target (as tests/CMakeLists.txt lists it)
  case $1 in
    stl|off|obj) echo "$mesh $corpus/$1" ;;
    3mf) echo "$data/3mf $mesh $corpus/3mf" ;;
    3mf_xml) echo "$corpus/3mf_xml" ;;
    svg|dxf) echo "$data/outline $mesh $corpus/$1" ;;
    *) echo "bench/fuzz.sh: unknown target $1" >&2; exit 2 ;;
  esac
}
# lib3mf's known leak of libzip memory, not a finding (tests/lsan.supp).
export LSAN_OPTIONS=suppressions=$here/tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}
status=0
for t in "${targets[@]}"; do
  bin=$build/bin/fuzz_$t
  [ -x "$bin" ] || { echo "bench/fuzz.sh: no $bin (build the fuzz targets first: see the top of this file)" >&2; exit 2; }
  work=$out/$t
  mkdir -p "$work/corpus"
  for d in $(seeds_for "$t"); do
    [ -d "$d" ] && find "$d" -maxdepth 1 -type f -exec cp -n {} "$work/corpus/" \;
  done
  # lib3mf's leak is in every 3MF read: libFuzzer would run LeakSanitizer
  # after nearly every input and report nothing new.
  leaks=1; case $t in 3mf*) leaks=0 ;; esac
  echo "fuzz_$t: $seconds s from $(ls "$work/corpus" | wc -l) seeds, into $work"
  if (cd "$work" && nice -n 10 "$bin" corpus -max_total_time="$seconds" -max_len=4096 \
        -timeout=20 -rss_limit_mb=4096 -detect_leaks=$leaks -print_final_stats=1 > log 2>&1); then
    grep -E '^(#[0-9]+|stat::number_of_executed_units|stat::peak_rss_mb)' "$work/log" | tail -3
  else
    status=1
    echo "fuzz_$t: CRASH (see $work/log):"
    grep -E 'ERROR|SUMMARY|fuzz check failed|Test unit written' "$work/log" | head -5
  fi
done
exit $status
