#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded number of executions. Usage: fuzz.sh BUILD_DIR SHARED_DIR RUNS
# Seeds come from ../shared (traces, task-spec cases) through each target's seed script
# tests/fuzz/seeds_<target>.py SHARED_DIR OUT_DIR; without ../shared a fuzzer starts from nothing.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/$1; shared=$2; runs=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
found=0
for target in "$build"/tests/fuzz/fuzz_*; do
  [[ -x $target && -f $target ]] || continue
  name=$(basename "$target")
  corpus=$work/$name; mkdir -p "$corpus"
  seeder=$root/tests/fuzz/seeds_${name#fuzz_}.py
  if [[ -d $shared && -f $seeder ]]; then python3 "$seeder" "$shared" "$corpus"; fi
  echo "fuzz: $name: $runs runs from $(find "$corpus" -type f | wc -l) seeds"
  found=$((found + 1))
  if ! (cd "$work" && ASAN_OPTIONS=detect_leaks=1 "$target" -runs="$runs" -max_len=65536 \
          -print_final_stats=1 "$corpus" > "$work/$name.log" 2>&1); then
    tail -60 "$work/$name.log"
    echo "fuzz: $name FAILED; the input that broke it is above (crash-* files in $work are lost on exit,"
    echo "      rerun tools/setup/fuzz.sh by hand to keep them)"
    exit 1
  fi
  grep -E 'stat::number_of_executed_units|Done [0-9]+ runs' "$work/$name.log" | sed "s/^/fuzz: $name: /"
done
((found > 0)) || { echo "fuzz: no fuzz targets found in $build/tests/fuzz"; exit 1; }
