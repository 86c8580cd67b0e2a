#!/usr/bin/env bash
# The speed race of issue 18 §6: rlbridge's Gymnasium environments against Gymnasium's own and
# EnvPool's, in one table from one process (tests/bench/python/env_step_speed.py):
#   tools/bench/python-race.sh [BUILD_DIR] [-- env_step_speed.py flags: --steps N --repeats K --only TEXT]
# BUILD_DIR (default build) must hold the built module (tools/setup/build.sh BUILD_DIR
# -DCMAKE_BUILD_TYPE=Release -- _native). EnvPool goes into its own venv, BUILD_DIR/venv-envpool,
# from tests/bench/python/requirements-envpool.txt (every version pinned), never into the project
# venv: it brings matplotlib and friends the project does not need. Idempotent: a stamp holding the
# requirements' hash makes a second run skip pip, so only the first run needs the network.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=build
if (($#)) && [[ $1 != -- ]]; then build=$1; shift; fi
[[ ${1:-} == -- ]] && shift
[[ $build == /* ]] && build_dir=$build || build_dir=$root/$build
venv=$build_dir/venv-envpool
requirements=$root/tests/bench/python/requirements-envpool.txt
native_dir=$build_dir/python/rlbridge
if ! compgen -G "$native_dir/_native*.so" >/dev/null; then
  echo "python-race: no rlbridge._native in $native_dir; build it first:" \
       "tools/setup/python-venv.sh $build/venv && tools/setup/build.sh $build -DCMAKE_BUILD_TYPE=Release -- _native" >&2
  exit 1
fi
if ! "$root/tools/setup/python-venv.sh" "$venv" "$requirements"; then
  echo "python-race: pip could not install $requirements into $venv (pip's error is above: no" \
       "network, or no envpool 1.2.5 wheel for this Python on $(uname -m)); the table" \
       "without EnvPool: build/venv/bin/python tests/bench/python/env_step_speed.py" >&2
  exit 1
fi
# The build's module and this checkout's Python files, as python/CMakeLists.txt gives the tests.
PYTHONPATH=$root/python${PYTHONPATH:+:$PYTHONPATH} RLBRIDGE_NATIVE_DIR=$native_dir \
  exec "$venv/bin/python" "$root/tests/bench/python/env_step_speed.py" "$@"
