#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever rlbridge needs to build and test that is missing.
# Idempotent: a second run installs nothing and takes a second.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libboost-dev libboost-system-dev   # Asio (header-only in Boost 1.74) and its system error codes
  libeigen3-dev libspdlog-dev libfmt-dev libcli11-dev
  nlohmann-json3-dev                  # --config FILE (JSON)
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev         # libFuzzer targets and sanitizer runtimes
  python3 python3-venv python3-pip python3-setuptools  # the Python 3 RL-Glue codec, its tests and its offline pip install
  python3-numpy                       # the codec's NumPy path and its test
  libcairo2-dev fonts-dejavu-core     # presenters: vector drawing, and one fixed font so frames are reproducible
  gnuplot-nox                         # rlbridge plot: learning curves (svg, png, pdf, cairolatex)
  chromium                            # the browser test of rlbridge ui (headless)
  libtinyxml2-dev                     # the octopus arm's configuration: the benchmark's XML (--env.config FILE)
  slurm-wlm munge                     # the Slurm test of rlbridge sweep: a real one-node slurmctld/slurmd with munge auth
  strace time                         # tools/bench/core_syscalls.sh: the core's system calls and CPU per relayed step
)
# The browser test drives Chromium with playwright-core from npm (pinned by its package-lock.json).
# Machines with their own Node.js (e.g. from NodeSource) keep it; others get Debian's.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: everything is installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
