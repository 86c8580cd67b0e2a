#!/usr/bin/env bash
# Creates (or brings up to date) the virtual environment the Python side builds and tests in:
#   python-venv.sh VENV_DIR [REQUIREMENTS]
# Installs REQUIREMENTS (default python/requirements.txt; every version pinned) from PyPI. Idempotent: a stamp holding
# the requirements' hash makes a second run a no-op. Nothing goes into the system Python.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
venv=$1
requirements=${2:-$root/python/requirements.txt}
stamp=$venv/.requirements.sha256
want=$(sha256sum "$requirements" | cut -d' ' -f1)
if [[ -x $venv/bin/python && -f $stamp && $(cat "$stamp") == "$want" ]]; then
  echo "python-venv: $venv is up to date"
  exit 0
fi
# The first python3 on PATH that can make a venv (Debian's python3-venv is installed by install-deps).
python=
for candidate in python3 /usr/bin/python3; do
  if command -v "$candidate" >/dev/null && "$candidate" -c 'import venv, ensurepip' 2>/dev/null; then
    python=$candidate; break
  fi
done
[[ -n $python ]] || { echo "python-venv: no python3 with venv and ensurepip (run tools/setup/install-deps.sh)" >&2; exit 1; }
echo "python-venv: creating $venv with $($python --version) and ${requirements#"$root"/}"
"$python" -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-input -r "$requirements"
echo "$want" > "$stamp"
