#!/usr/bin/env bash
# Creates the Python virtual environment <repo>/.venv for the tools of contrib/ (the
# post-processing package eunoe-post and the plot scripts of other areas) and installs
# numpy, scipy, matplotlib, pyvista, pytest, sympy (tests/fluid/generate_manufactured_flow.py)
# and ./contrib/postprocessing into it, at the exact versions of contrib/python-constraints.txt
# (the ones the test suites passed with; scripts/refresh-python-pins.sh updates them).
# Idempotent: when everything is already there, at the pinned versions, it only checks and
# returns in seconds. EUNOE_PYTHON_UNPINNED=1 installs the newest packages instead (what
# scripts/refresh-python-pins.sh uses to try them); EUNOE_VENV=<folder> makes another venv.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
venv="${EUNOE_VENV:-$repo/.venv}"
py="$venv/bin/python"
constraints="$repo/contrib/python-constraints.txt"
packages=(numpy scipy matplotlib pyvista pytest sympy)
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
pin_opts=(-c "$constraints")
if [ "${EUNOE_PYTHON_UNPINNED:-0}" = "1" ]; then
  pin_opts=(--upgrade)
fi
# Quick path: every pinned package is installed at its pinned version (or, unpinned,
# the packages import), and eunoe-post is installed from this checkout (editable, so edits
# to contrib/postprocessing need no re-install).
if "$py" - "$pkg_dir" "$constraints" "${EUNOE_PYTHON_UNPINNED:-0}" <<'PY' 2>/dev/null
import sys, pathlib
from importlib import metadata
import numpy, scipy, matplotlib, pyvista, pytest, sympy  # noqa: F401
import eunoe_post
src = pathlib.Path(sys.argv[1]).resolve() / "src"
if not pathlib.Path(eunoe_post.__file__).resolve().is_relative_to(src):
    sys.exit(1)
if sys.argv[3] != "1":
    for line in pathlib.Path(sys.argv[2]).read_text().splitlines():
        line = line.split("#")[0].strip()
        if "==" in line:
            name, version = line.split("==")
            if metadata.version(name) != version:
                sys.exit(1)
PY
then
  echo "install-python-dependencies.sh: $venv is up to date"
  exit 0
fi
pip_opts=(-q --disable-pip-version-check)
"$py" -m pip install "${pip_opts[@]}" "${pin_opts[@]}" pip setuptools wheel
"$py" -m pip install "${pip_opts[@]}" "${pin_opts[@]}" "${packages[@]}"
"$py" -m pip install "${pip_opts[@]}" "${pin_opts[@]}" -e "$pkg_dir"
if [ "${EUNOE_PYTHON_UNPINNED:-0}" = "1" ]; then
  echo "install-python-dependencies.sh: installed the newest packages (unpinned) into $venv"
else
  echo "install-python-dependencies.sh: installed the pinned packages ($constraints) into $venv"
fi
