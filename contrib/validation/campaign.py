"""The runs of issue 12's validation campaign (thesis Chapter 6) and their fixed data.

One place for what every script of contrib/validation needs: the particles (thesis
Table 6.4 and Appendix B.2), the liquid (Table 6.4), the column, and the list of runs
(inlet velocity, drag law, lift). doc/validation.md explains the choices.
"""

import math
import re
from dataclasses import dataclass

# Thesis Table 6.4: water at 30 C.
RHO_F = 996.78  # kg/m3
MU = 8.352e-4  # Pa s
NU = 8.379e-7  # m2/s, MU / RHO_F rounded as in the run files
G = 9.81
RADIUS = 0.05  # m, the column (Table 6.4: D_b = 10 cm)
AREA_CIRCLE = math.pi * RADIUS**2
# subdivided_cylinder at initial refinement 2: a 16-sided section with its vertices on
# the circle, area (16/2) R^2 sin(2 pi / 16) (the fluid solves on it).
N_SIDES = 16
AREA_MESH = 0.5 * N_SIDES * RADIUS**2 * math.sin(2 * math.pi / N_SIDES)
DISTRIBUTOR_X = -0.45  # m, the floating wall of Appendix B.2
COLUMN_HEIGHT = 1.0  # m, above the distributor (flows-through of Chapter 7: H / U)


@dataclass(frozen=True)
class Particle:
    name: str
    number: int
    diameter: float  # m
    density: float  # kg/m3
    terminal_velocity: float  # m/s, measured (Table 6.2)
    output_frequency: int  # fluid steps between outputs (Table 6.4: 0.10 s / 0.25 s)
    time_end: float  # s (Table 6.4: 20 s alumina, 35 s alginate)
    average_window: float  # s, the least averaging after the pseudo-steady state (issue 20)

    @property
    def volume(self):
        return self.number * math.pi * self.diameter**3 / 6

    @property
    def mass(self):
        return self.density * self.volume

    def buoyant_weight_per_area(self, area):
        """Eq. 6.35: N V_p (rho_p - rho_f) g / A (Pa)."""
        return self.volume * (self.density - RHO_F) * G / area


# Appendix B.2's alumina (0.003087 m, 3585.9 kg/m3: 3.999 kg); Table 6.4's alginate.
ALUMINA = Particle("alumina", 72400, 0.003087, 3585.9, 0.4802, 100, 20.0, 3.0)
ALGINATE = Particle("alginate", 107960, 0.00266, 1029.0, 0.0303, 250, 35.0, 5.0)
# Issue 20: a window whose fitted drift moves the voidage by more than this is not
# pseudo-steady.
MAX_DRIFT_EPS = 0.005
# s: the drift-free window must also exist on the series this much shorter (analyse_run)
CONFIRM_S = 1.0
PARTICLES = {p.name: p for p in (ALUMINA, ALGINATE)}


@dataclass(frozen=True)
class Run:
    name: str
    particle: Particle
    U: float  # m/s
    drag: str = "rong"
    lift: bool = True
    # "spread": the particles spread over the drag-balance height (spread_bed.py);
    # "packed": the bed packed by the DEM alone as in Appendix B.1 (packing_prm), read
    # from its checkpoint (issue 20's start check).
    start: str = "spread"

    @property
    def folder(self):
        return "lsfb-" + self.particle.name

    @property
    def packing(self):
        """The name of the DEM packing a packed run starts from (its checkpoint prefix)."""
        return "packing-" + self.particle.name


def write_atomically(path, write):
    """Write through a temporary file renamed over ``path`` (a pathlib.Path): an
    interrupted script leaves the last complete file, never half of one."""
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w") as f:
        write(f)
    tmp.replace(path)


def flow_rate_to_velocity(q_l_min):
    return q_l_min / 60e3 / AREA_CIRCLE


# Issue 12, runs 1-4 (flow rates of Table 6.3: 40, 57.5, 74 L/min; 2 and 5 L/min).
RUNS = [
    Run("alumina-U0.0849", ALUMINA, 0.0849),
    Run("alumina-U0.1220", ALUMINA, 0.1220),
    Run("alumina-U0.1570", ALUMINA, 0.157033),
    Run("alumina-U0.1570-nolift", ALUMINA, 0.157033, lift=False),
    Run("alumina-U0.1220-difelice", ALUMINA, 0.1220, drag="difelice"),
    Run("alumina-U0.1220-beetstra", ALUMINA, 0.1220, drag="beetstra"),
    Run("alumina-U0.1220-gidaspow", ALUMINA, 0.1220, drag="gidaspow"),
    Run("alumina-U0.1220-gidaspow_lethe", ALUMINA, 0.1220, drag="gidaspow_lethe"),
    Run("alginate-U0.00424", ALGINATE, 0.00424),
    Run("alginate-U0.0106", ALGINATE, 0.0106),
    # Issue 20's start check: the packed start against the spread start at one velocity
    # per particle (the same pseudo-steady voidage within 0.01).
    Run("alumina-U0.1570-packed", ALUMINA, 0.157033, start="packed"),
    Run("alginate-U0.0106-packed", ALGINATE, 0.0106, start="packed"),
    # The alginate start check failed (sixteenth session: -0.018), so the alginate
    # campaign moves to packed starts: its other velocity from the same packing.
    Run("alginate-U0.00424-packed", ALGINATE, 0.00424, start="packed"),
]
RUNS_BY_NAME = {r.name: r for r in RUNS}
# Issue 20: the packed and the spread start reach the same pseudo-steady voidage within
# this, or the campaign moves to packed starts.
START_CHECK_EPS = 0.01


def start_check(rows):
    """Issue 20's start check from summary rows (dicts with run, eps, eps_sem, state):
    one dict per packed run whose spread twin (the same name without `-packed`) has a
    row, with the difference of their voidages, its standard error (the two SEMs in
    quadrature), and the verdict: `pass` or `fail` once both are averaged, `pending`
    before."""
    by_name = {r["run"]: r for r in rows}
    checks = []
    for run in RUNS:
        if run.start != "packed" or run.name not in by_name:
            continue
        twin = by_name.get(run.name[:-len("-packed")])
        if twin is None:
            continue
        mine = by_name[run.name]
        d = float(mine["eps"]) - float(twin["eps"])
        se = math.hypot(float(mine["eps_sem"]), float(twin["eps_sem"]))
        done = mine["state"] == "averaged" and twin["state"] == "averaged"
        verdict = ("pass" if abs(d) <= START_CHECK_EPS else "fail") if done else "pending"
        checks.append({"packed": run.name, "spread": twin["run"], "eps_packed":
                       float(mine["eps"]), "eps_spread": float(twin["eps"]),
                       "difference": d, "difference_sem": se, "verdict": verdict})
    return checks

# The thesis's RMSE (Eq. 6.38) of the bed voidage from experiment over its inlet
# conditions (8 alumina, 7 alginate): its simulations and Richardson-Zaki (Chapter 6).
THESIS_RMSE = {"alumina": {"simulation": 0.0156, "richardson_zaki": 0.0417},
               "alginate": {"simulation": 0.0347, "richardson_zaki": 0.0618}}
# Against what our voidages are compared (we have no experimental voidages as numbers):
RMSE_REFERENCES = (("drag_balance", "eps_drag_balance"), ("rz_k", "eps_rz_k"),
                   ("rz_k1", "eps_rz_k1"))


def campaign_starts(checks):
    """The start each particle's campaign uses, from start_check's dicts: issue 20 moves
    a particle to packed starts once its start check has failed; a passed or pending
    check keeps the spread start the runs began with."""
    starts = {name: "spread" for name in PARTICLES}
    for c in checks:
        if c["verdict"] == "fail":
            starts[RUNS_BY_NAME[c["packed"]].particle.name] = "packed"
    return starts


def voidage_rmse(rows, starts=None):
    """Eq. 6.38 per particle over the averaged runs that stand for an inlet velocity:
    Rong, lift, and the particle's start in @p starts (default: campaign_starts of the
    rows' start checks), against each of our predictions (RMSE_REFERENCES), with the
    runs counted and the start named. Rows are summary rows (dicts); a particle without
    such a run is left out."""
    if starts is None:
        starts = campaign_starts(start_check(rows))
    out = {}
    for name in PARTICLES:
        mine = [r for r in rows if r["particle"] == name and r["state"] == "averaged"
                and r["drag"] == "rong" and r["lift"] == "on"
                and RUNS_BY_NAME[r["run"]].start == starts[name]]
        if not mine:
            continue
        res = {"runs": len(mine), "velocities": sorted(float(r["U_m_s"]) for r in mine),
               "start": starts[name]}
        for key, column in RMSE_REFERENCES:
            res[key] = math.sqrt(sum((float(r["eps"]) - float(r[column])) ** 2
                                     for r in mine) / len(mine))
        out[name] = res
    return out


# Appendix B.1's packing per particle: the batch size of B.1's comment for alginate
# (79,600), B.1's own 48,841 for alumina.
PACKING_BATCH = {"alumina": 48841, "alginate": 79600}


def prediction(run, path):
    """The row of predictions.csv (@p path, make_runs.py) for @p run's particle and U."""
    import csv
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["particle"] == run.particle.name and abs(float(r["U_m_s"]) - run.U) < 1e-9:
                return r
    raise SystemExit(f"{path}: no prediction for {run.name}: run make_runs.py")


def progress_segments(log_text):
    """(simulated seconds, core-s per simulated s of its last progress line) of each
    invocation in an eunoe-fluid-particles log (each starts with a '# ' line): the
    progress lines `t = T s ... R core-s per simulated s`, the first one fluid step
    (1e-3 s) after the invocation's start."""
    segments, last, start = [], None, None
    for line in log_text.splitlines():
        if line.startswith("# "):
            if last is not None:
                segments.append(last)
            last, start = None, None
            continue
        m = re.match(r"t = ([0-9.e+-]+) s .* ([0-9.e+-]+) core-s per simulated s", line)
        if m:
            t, c = float(m.group(1)), float(m.group(2))
            if start is None:
                start = t - 1e-3
            last = (t - start, c)
    if last is not None:
        segments.append(last)
    return segments

