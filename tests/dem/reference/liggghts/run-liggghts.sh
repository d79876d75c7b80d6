#!/usr/bin/env bash
# Regenerate liggghts-collisions.csv: head-on particle-particle and particle-wall collisions
# with LIGGGHTS 3.8 (Hertz + tangential history, no rolling friction, no cohesion, no gravity).
#
# Usage: ./run-liggghts.sh [output.csv]
#   env LIGGGHTS   LIGGGHTS binary (default: liggghts from PATH)
#   env DT         time step in s (default 1e-7)
#   env TEND       simulated time in s (default 2e-3)
#   env RESTITUTIONS  list of e values (default "0.2 0.5 0.9 1.0")
#   env KEEP=1     keep the temporary run folder (its path is printed)
# Runs serially (one process); each run takes well under a second.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${1:-$here/liggghts-collisions.csv}"
lig="${LIGGGHTS:-liggghts}"
dt="${DT:-1e-7}"
tend="${TEND:-2e-3}"
es="${RESTITUTIONS:-0.2 0.5 0.9 1.0}"

command -v "$lig" >/dev/null || { echo "LIGGGHTS binary '$lig' not found" >&2; exit 1; }
tmp="$(mktemp -d "${TMPDIR:-/tmp}/liggghts-collisions.XXXXXX")"
if [[ "${KEEP:-0}" != 1 ]]; then trap 'rm -rf "$tmp"' EXIT; else echo "run folder: $tmp" >&2; fi

for case in particle_particle particle_wall; do
  inp="$here/${case//_/-}.in"
  for e in $es; do
    log="$tmp/${case}_e${e}.log"
    (cd "$tmp" && "$lig" -echo none -log none -var e "$e" -var dt "$dt" -var tend "$tend" \
        -in "$inp" >"$log" 2>&1) || { echo "LIGGGHTS failed for $case e=$e:" >&2; tail -5 "$log" >&2; exit 1; }
  done
done

python3 - "$tmp" "$out" "$dt" $es <<'PY'
import re, sys
tmp, out, dt_s = sys.argv[1], sys.argv[2], sys.argv[3]
es = sys.argv[4:]

def parse(path):
    """Return (version, rows); rows are dicts of the per-step thermo columns."""
    version, cols, rows = None, None, []
    for line in open(path):
        m = re.match(r"LIGGGHTS \(Version (.*?),", line)
        if m: version = m.group(1)
        f = line.split()
        if f and f[0] == "Step": cols = f; continue
        if line.startswith("Loop time"): cols = None; continue
        if cols and len(f) == len(cols):
            try: rows.append(dict(zip(cols, map(float, f))))
            except ValueError: pass
    return version, rows

def contact(rows):
    """Contact start/end times (linear interpolation of the overlap's zero crossings),
    number of steps with non-zero force, and the maximum overlap."""
    ov = [r["ov"] for r in rows]
    t = [r["Time"] for r in rows]
    inside = [i for i, o in enumerate(ov) if o > 0.0]
    assert inside, "no contact"
    i0, i1 = inside[0], inside[-1]
    assert inside == list(range(i0, i1 + 1)), "more than one contact period"
    assert 0 < i0 and i1 + 1 < len(rows), "contact not resolved inside the run"
    ts = t[i0-1] + (0.0 - ov[i0-1]) / (ov[i0] - ov[i0-1]) * (t[i0] - t[i0-1])
    te = t[i1] + (0.0 - ov[i1]) / (ov[i1+1] - ov[i1]) * (t[i1+1] - t[i1])
    nforce = sum(1 for r in rows if r["fx1"] != 0.0)
    return te - ts, nforce, max(ov)

hdr = ["case", "restitution", "approach_speed_m_s", "rebound_speed_m_s", "effective_restitution",
       "contact_duration_s", "max_overlap_m", "liggghts_version", "dt_s"]
lines = [",".join(hdr)]
for case in ("particle_particle", "particle_wall"):
    for e in es:
        version, rows = parse(f"{tmp}/{case}_e{e}.log")
        first, last = rows[0], rows[-1]
        if case == "particle_particle":
            approach = first["vx1"] - first["vx2"]
            rebound = last["vx2"] - last["vx1"]
        else:
            approach = -first["vx1"]
            rebound = last["vx1"]
        dur, nforce, maxov = contact(rows)
        lines.append(",".join([case, e, "%.10g" % approach, "%.10g" % rebound,
                               "%.10g" % (rebound / approach), "%.10g" % dur, "%.10g" % maxov,
                               version, dt_s]))
        print(f"{case:18s} e={e:4s} e_eff={rebound/approach:.6f} contact={dur:.6e} s "
              f"({nforce} steps with force) max_overlap={maxov:.6e} m", file=sys.stderr)
open(out, "w").write("\n".join(lines) + "\n")
print(f"wrote {out}", file=sys.stderr)
PY
