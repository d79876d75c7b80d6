#!/usr/bin/env bash
# Refreshes contrib/python-constraints.txt: makes a scratch venv with the newest packages
# (unpinned), runs contrib/'s Python test suites in it (postprocessing and validation, as
# ctest's postprocessing_pytest and validation_pytest do), and only when both pass writes
# the new exact versions and prints what changed. When a suite fails, the pins stay as they
# are, the failure is printed and the exit status is 1. The scratch venv is removed unless
# EUNOE_KEEP_VENV=1. The test that runs eunoe-particles needs build/bin (EUNOE_BINARY_DIR);
# without a build it is skipped and the script says so.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
constraints="$repo/contrib/python-constraints.txt"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/eunoe-pins.XXXXXX")
cleanup() { if [ "${EUNOE_KEEP_VENV:-0}" != "1" ]; then rm -rf "$scratch"; else echo "scratch venv kept: $scratch/venv"; fi; }
trap cleanup EXIT
venv="$scratch/venv"
EUNOE_VENV="$venv" EUNOE_PYTHON_UNPINNED=1 bash scripts/install-python-dependencies.sh
binary_env=()
if [ -x "$repo/build/bin/eunoe-particles" ]; then
  binary_env=(EUNOE_BINARY_DIR="$repo/build")
else
  echo "refresh-python-pins.sh: no build/bin/eunoe-particles: the test that runs it is skipped"
fi
status=0
for suite in contrib/postprocessing/tests contrib/validation/tests; do
  echo "refresh-python-pins.sh: pytest $suite"
  env "${binary_env[@]}" MPLBACKEND=Agg "$venv/bin/python" -m pytest -q -p no:cacheprovider "$suite" || status=1
done
new="$scratch/constraints.txt"
{
  sed -n '/^#/p' "$constraints" | sed "s/Refreshed [0-9-]*\./Refreshed $(date +%F)./"
  "$venv/bin/python" -m pip freeze --all --exclude-editable --disable-pip-version-check | grep -v '^#'
} > "$new"
echo "refresh-python-pins.sh: changes against the pins (old -> new):"
"$venv/bin/python" - "$constraints" "$new" <<'PY'
import sys
def pins(path):
    out = {}
    for line in open(path):
        line = line.split("#")[0].strip()
        if "==" in line:
            k, v = line.split("==")
            out[k.lower()] = v
    return out
old, new = pins(sys.argv[1]), pins(sys.argv[2])
changed = False
for k in sorted(set(old) | set(new)):
    if old.get(k) != new.get(k):
        changed = True
        print(f"  {k}: {old.get(k, '(none)')} -> {new.get(k, '(removed)')}")
if not changed:
    print("  none")
PY
if [ "$status" != "0" ]; then
  echo "refresh-python-pins.sh: a suite FAILED with the newest packages; the pins are unchanged" >&2
  exit 1
fi
cp "$new" "$constraints"
echo "refresh-python-pins.sh: both suites passed; wrote $constraints"
