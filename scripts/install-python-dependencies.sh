#!/usr/bin/env bash
# Creates the Python virtual environment <repo>/.venv for the tools of contrib/ (the
# post-processing package eunoe-post and the plot scripts of other areas) and installs
# numpy, scipy, matplotlib, pyvista, pytest, sympy (tests/fluid/generate_manufactured_flow.py)
# and ./contrib/postprocessing into it.
# Idempotent: when everything is already there it only checks and returns in seconds.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
venv="$repo/.venv"
py="$venv/bin/python"
# Python >= 3.11 (contrib/postprocessing/pyproject.toml); Debian 12 ships 3.11.
python3 - <<'PY'
import sys
if sys.version_info < (3, 11):
    sys.exit(f"install-python-dependencies.sh: Python >= 3.11 needed, found {sys.version.split()[0]}")
PY
if [ ! -x "$py" ]; then
  python3 -m venv "$venv"
fi
pkg_dir="$repo/contrib/postprocessing"
# Quick path: the third-party packages import and the package is installed from this
# checkout (editable, so edits to contrib/postprocessing need no re-install).
if "$py" - "$pkg_dir" <<'PY' 2>/dev/null
import sys, pathlib
import numpy, scipy, matplotlib, pyvista, pytest, sympy  # noqa: F401
import eunoe_post
src = pathlib.Path(sys.argv[1]).resolve() / "src"
sys.exit(0 if pathlib.Path(eunoe_post.__file__).resolve().is_relative_to(src) else 1)
PY
then
  echo "install-python-dependencies.sh: $venv is up to date"
  exit 0
fi
pip_opts=(-q --disable-pip-version-check)
"$py" -m pip install "${pip_opts[@]}" --upgrade pip setuptools wheel
"$py" -m pip install "${pip_opts[@]}" numpy scipy matplotlib pyvista pytest sympy
"$py" -m pip install "${pip_opts[@]}" -e "$pkg_dir"
echo "install-python-dependencies.sh: installed into $venv"
