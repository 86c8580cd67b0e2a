#!/usr/bin/env bash
# System calls and CPU of `rlbridge core` per relayed step (issue 21): one session of grid +
# Q-learning served by `rlbridge serve-env` / `serve-agent`, driven step by step (RL_step: a
# per-step report column) by `rlbridge experiment`, relayed by a core run once under `strace -c -f`
# (calls per step by name) and once under /usr/bin/time (user + system CPU per step; strace would
# inflate it). The reference rl_glue is not installed here; compare two builds of our core instead.
# Usage: tools/bench/core_syscalls.sh [path/to/rlbridge] [steps]   (default build/tools/rlbridge, 5000)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
binary=${1:-$root/build/tools/rlbridge}
steps=${2:-5000}
command -v strace >/dev/null || { echo "core_syscalls: strace is missing (tools/setup/install-deps.sh)" >&2; exit 1; }
work=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$work"' EXIT

# Runs one session through a core started as "$@" (a wrapper, then the core's own arguments).
session() {
  : > "$work/core.out"
  "$@" core --port 0 --sessions 1 > "$work/core.out" 2> "$work/core.err" &
  local core=$!
  pids+=("$core")
  local port=""
  for ((i = 0; i < 2000; i++)); do  # readiness: the "listening ... port=N" line, at most 20 s
    port=$(sed -n 's/.*port=\([0-9]*\).*/\1/p' "$work/core.out" | head -1)
    [[ -n $port ]] && break
    sleep 0.01
  done
  [[ -n $port ]] || { echo "core_syscalls: the core printed no port: $(cat "$work/core.err")" >&2; exit 1; }
  "$binary" serve-env grid --port "$port" > /dev/null 2>&1 &
  pids+=($!)
  "$binary" serve-agent q-learning --port "$port" > /dev/null 2>&1 &
  pids+=($!)
  (cd "$work" && rm -rf out && timeout 600 "$binary" experiment --port "$port" --episodes 0 --total-steps "$steps" --out out \
     --report file=steps.csv,every=experiment,columns=reward:sum > /dev/null 2>&1)
  wait "$core"
}

session strace -f -c -o "$work/strace.txt" "$binary"
echo "strace -c -f of the core, $steps relayed steps (calls per step):"
awk -v steps="$steps" '$1 ~ /^[0-9.]+$/ && NF >= 5 && $NF != "total" {
    name = $NF; calls = $4; errors = (NF == 6 ? $5 : 0)
    if (calls / steps >= 0.05) printf "  %-14s %8.2f per step%s\n", name, calls / steps, errors ? sprintf(" (%.2f failed)", errors / steps) : ""
    if (calls / steps >= 0.05) total += calls / steps
  } END { printf "  %-14s %8.2f per step\n", "total", total }' "$work/strace.txt"

session /usr/bin/time -f '%U %S' -o "$work/time.txt" "$binary"
read -r user system < "$work/time.txt"
awk -v u="$user" -v s="$system" -v steps="$steps" \
  'BEGIN {printf "core CPU (/usr/bin/time, user %s s + system %s s): %.1f us per relayed step\n", u, s, (u + s) * 1e6 / steps}'
