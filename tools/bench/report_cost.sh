#!/usr/bin/env bash
# What the default per-episode report costs a fast run: 10^7 grid + Q-learning steps (about
# 650 k short episodes, so 650 k rows) with the default report against one row at the end (no
# report to speak of). Prints each repeat's wall/user/system seconds (/usr/bin/time) and the ratio
# of the median CPU times (user + system: on a shared machine wall time measures the neighbours);
# issue 21 asks for at most 1.10.
# Usage: tools/bench/report_cost.sh [path/to/rlbridge] [repeats]   (default build/tools/rlbridge, 3)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
binary=${1:-$root/build/tools/rlbridge}
repeats=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run=("$binary" run --env grid --agent q-learning --episodes 0 --total-steps 10000000 --seed 1 --out "$work/out")

# Prints "wall user system" of one run, its output folder removed afterwards.
measure() {
  /usr/bin/time -f '%e %U %S' -o "$work/time" "${run[@]}" "$@" > /dev/null 2>&1
  cat "$work/time"
  rm -rf "$work/out"
}

median() { sort -n | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }

declare -A cpu
for setting in default none; do
  : > "$work/$setting.cpus"
  for ((i = 1; i <= repeats; i++)); do
    if [[ $setting == default ]]; then times=$(measure); else times=$(measure --report file=end.csv,every=experiment,columns=episode); fi
    echo "$setting report, repeat $i: wall user system = $times s"
    awk "{print \$2 + \$3}" <<< "$times" >> "$work/$setting.cpus"
  done
  cpu[$setting]=$(median < "$work/$setting.cpus")
done
awk -v d="${cpu[default]}" -v n="${cpu[none]}" \
  'BEGIN {printf "median CPU (user + system): default report %.2f s, no report %.2f s, ratio %.3f\n", d, n, d / n}'
