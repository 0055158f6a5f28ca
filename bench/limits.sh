#!/usr/bin/env bash
# How soon limits stop hostile and heavy scripts (issue 16): each case runs
# `versor` under GNU time with a limit and prints its exit status, its wall
# time, how long after the limit it stopped (after_s; the goal is under
# 0.5 s), its peak memory, and the first line of its message. Not a test:
# nothing here asserts a time.
#   bench/limits.sh [build-dir] [case ...]   (default: build, every case)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}; shift || true
versor="$build/bin/versor"
[ -x "$versor" ] || { echo "bench/limits.sh: no $versor (build first: .ci/setup)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench/limits.sh: needs GNU time (apt-get install time)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# name | script in bench/limits | the limit in seconds (0: none, only the default) | more flags
all_cases=(
  "union64|union64.lua|0.3|"
  "disjoint1000|disjoint1000.lua|5|"
  "polyhedron400k|polyhedron400k.lua|2|"
  "gsub|gsub.lua|1|"
  "spheres200k|spheres200k.lua|0|"
  "spheres200k_cgal|spheres200k.lua|0|--engine cgal"
  "extrude1m|extrude1m.lua|3|"
  "import_stl|import_stl.lua|0.3|"
)
# A case that reads a file runs on a copy of its script beside the file,
# which versor writes first (once a run): import_stl reads big.stl.
script_dir() {
  if [ "$1" = import_stl ]; then
    if [ ! -f "$out/big.stl" ]; then
      "$versor" "$here/limits/big_stl.lua" -o "$out/big.stl" >/dev/null
    fi
    cp "$here/limits/import_stl.lua" "$out/"
    echo "$out"
  else
    echo "$here/limits"
  fi
}
want=("$@")
printf '%-17s %6s %8s %8s %9s  %s\n' case status wall_s after_s peak_MiB message
for c in "${all_cases[@]}"; do
  IFS='|' read -r name script limit flags <<<"$c"
  if [ ${#want[@]} -gt 0 ] && [[ ! " ${want[*]} " == *" $name "* ]]; then continue; fi
  args=("$(script_dir "$name")/$script" -o "$out/$name.stl" $flags)
  [ "$limit" != 0 ] && args+=(--max-seconds "$limit")
  set +e
  /usr/bin/time -f '%e %M' -o "$out/time" "$versor" "${args[@]}" >"$out/stdout" 2>"$out/stderr"
  status=$?
  set -e
  read -r wall kib < <(tail -n 1 "$out/time")
  after=$(awk -v w="$wall" -v l="$limit" 'BEGIN { if (l == 0) print "-"; else printf "%.2f", w - l }')
  message=$(head -c 150 "$out/stderr" | head -n 1)
  [ -n "$message" ] || message=$(head -n 1 "$out/stdout")
  printf '%-17s %6s %8s %8s %9d  %s\n' "$name" "$status" "$wall" "$after" $((kib / 1024)) "$message"
done
