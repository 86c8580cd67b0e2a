#!/usr/bin/env bash
# Installs the native Python module rlbridge (pyproject.toml at the repository root) into a build
# folder's venv:  python-module.sh BUILD_DIR   (the venv is BUILD_DIR/venv, python-venv.sh makes it)
# scikit-build-core builds the top-level CMake project in BUILD_DIR/skbuild, which persists, so a
# second install only relinks what changed. --no-build-isolation --no-index: the venv already holds
# the pinned build dependencies (nanobind, scikit-build-core), nothing is downloaded.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/$1
echo "python-module: pip install rlbridge into $build/venv (build folder $build/skbuild)"
"$build/venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-input --no-build-isolation \
  --no-deps --no-index --config-settings=build-dir="$build/skbuild" "$root"
