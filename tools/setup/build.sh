#!/usr/bin/env bash
# Configures and builds one flavour of rlbridge. Usage: build.sh DIR [cmake options...] [-- targets...]
# Shared by main-job and test so that both build the same way.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$1; shift
options=(); targets=()
while (($#)); do
  if [[ $1 == -- ]]; then shift; targets=("$@"); break; fi
  options+=("$1"); shift
done
cmake -S "$root" -B "$root/$dir" -G Ninja -Wno-dev "${options[@]}" > "$root/$dir.configure.log" 2>&1 \
  || { cat "$root/$dir.configure.log"; exit 1; }
if ((${#targets[@]})); then
  cmake --build "$root/$dir" -j "$(nproc)" --target "${targets[@]}"
else
  cmake --build "$root/$dir" -j "$(nproc)"
fi
