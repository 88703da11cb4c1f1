#!/usr/bin/env bash
# Creates (or updates) the Python virtual environment the tests use: evo for cross-checking the
# trajectory evaluator, pytest and NumPy for the Python bindings' tests. Packages come from PyPI
# (scripts/python-requirements.txt); nothing is vendored.
#   scripts/python-env.sh DIR
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
env_dir=${1:?usage: python-env.sh DIR}
requirements=$here/scripts/python-requirements.txt
stamp=$env_dir/.requirements
if [[ -x $env_dir/bin/python && -f $stamp ]] && cmp -s "$requirements" "$stamp"; then exit 0; fi
python3 -m venv "$env_dir"
"$env_dir/bin/python" -m pip install -q --upgrade pip
"$env_dir/bin/python" -m pip install -q -r "$requirements"
cp "$requirements" "$stamp"
