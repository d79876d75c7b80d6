#!/usr/bin/env python3
"""Results of one validation run (issue 12): a row of doc/validation/summary.csv and the
run's small result files in doc/validation/<run>/.

    analyse_run.py <run> [--run-dir DIR] [--window W] [--min-transient T]
                         [--no-frames] [--series-from-doc]

Reads DIR/output-<run>/ (DIR = $HOME/eunoe-runs/<run>, run_case.py's folder): the time
series (pressure drop, bed height, bed voidage by the pressure slope, the support budget,
every fluid step), log.txt (the cost), the fluid frames (channelling, radial voidage) and
the particle frames (what carries the bed; the mixing indices at 0.157033 m/s, written to
mixing.csv and mixing_summary.json).

Issue 20's protocol:
- pseudo-steady state (thesis 6.5): the bed voidage enters the band of 3 standard
  deviations around its mean over the last `window` seconds (default: the particle's
  averaging window, 3 s alumina, 5 s alginate; at most half the run), not before
  `min-transient` (0.5 s: the impulsive start);
- the drift: the fitted slope of the voidage from the bed height, 1 - N V_p / (A H(t)),
  over a window;
- the averaging window: the earliest start, from that entry on in 0.1 s steps, whose
  window to the end lasts at least the particle's averaging window, whose drift moves
  the voidage from the bed height by at most 0.005, and on which the reported voidage
  (the pressure slope) shows no trend beyond 0.005 that its noise resolves (the line
  fitted to 10 batch means, |change| <= 0.005 or |slope| < 2 SE), and whose reported
  voidage has the same mean over the window's first 30 % as over its last half (within
  0.005, or within 3 SE of the last half's noise), and whose reported voidage's 10
  batch means are as independent as those errors take them to be: their residuals about
  the trend's line not positively autocorrelated (Durbin-Watson, 5 %), or none beyond
  0.005 (`pseudo_steady_start`).
  A noisy voidage enters its band while the bed still contracts, and a window that keeps
  the contraction never passes. The second test is the eleventh session's: the alginate
  beds' heights went U-shaped (contraction, then re-expansion), which fits a small
  height drift while the pressure-slope voidage still rose through the window. The
  third is the twelfth session's: alginate-U0.00424's voidage fell and came back inside
  a window of 0.5-13 s (a V), which fits a line within its residuals. The fourth is the
  fourteenth session's: alumina-U0.0849's 3.5 s window was shorter than its bed's slow
  swing (about 4 s), and two attempts' means differed by 3 combined SE;
- `state`: "averaged" once such a window exists, both now and on the series cut
  `CONFIRM_S` (1 s) shorter (one lucky fit does not end a run); else "running", with the
  statistics from the entry on;
- the statistics over the window: mean, standard deviation and the standard error of
  the mean by batch means (10 batches).

`--no-frames` skips the .vtu analysis and keeps the frames' results of the run's last
summary_row.json, with `frames_from_s`, the window start they were averaged from.
`--series-from-doc` applies the protocol again to the committed time series
(doc/validation/<run>/time_series.csv, every 10th fluid step) of a run whose folder is
gone: it implies --no-frames and keeps the last summary's cost.
"""

import argparse
import csv
import json
import math
import re
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402
from campaign import write_atomically  # noqa: E402

ROOT = HERE.parent.parent
sys.path.insert(0, str(ROOT / "contrib/postprocessing/src"))
from eunoe_post.fluidized_bed.steady_state import (batch_means, drift,  # noqa: E402
                                                   drift_free_start,
                                                   find_pseudo_steady_state,
                                                   pseudo_steady_start,
                                                   residual_correlation, trend)
from eunoe_post.io import read_pvd  # noqa: E402

SUMMARY_COLUMNS = ["run", "particle", "U_m_s", "drag", "lift", "dp_Pa", "dp_std_Pa",
                   "dp_expected_Pa", "eps", "eps_std", "eps_drag_balance", "eps_rz_k",
                   "eps_rz_k1", "t_steady_s", "t_end_s", "core_s_per_sim_s", "dp_sem_Pa",
                   "eps_sem", "drift_eps_per_s", "support_fluid", "state"]
RUNS_HOME = Path.home() / "eunoe-runs"
RING = 0.8  # channelling: outer ring r > 0.8 R (issue 12)
MIXING_U = 0.157033  # m/s: the runs whose mixing issue 20 asks for
RADIAL_BINS = 5  # 1 cm rings: the 6 x 16 section's cell centres lie at scattered radii


def read_series(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no rows yet")
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def read_previous_summary(path):
    """The run's last summary_row.json ({} before its first analysis)."""
    if not path.exists():
        return {}
    with open(path) as f:
        return json.load(f)


FRAME_KEYS = ("channelling", "fluid_support", "mixing_flows_through")


def frame_results(previous):
    """The frames' results of the last summary, kept by a run analysed without its
    frames, with the window start they were averaged from (`frames_from_s`; older
    summaries did not record it: their window's start)."""
    pe = previous.get("extra", {})
    kept = {k: pe[k] for k in FRAME_KEYS if k in pe}
    if kept:
        kept["frames_from_s"] = pe.get("frames_from_s", pe.get("average_from_s"))
    return kept


def write_series(f, s):
    w = csv.writer(f, lineterminator="\n")
    keys = list(s)
    w.writerow(keys)
    for i in range(0, len(s["time"]), 10):
        w.writerow([f"{s[k][i]:.6g}" for k in keys])


def cost(log):
    """The last progress line's core-seconds per simulated second of each invocation,
    weighted by the simulated time it covered (a continued run has several). Wall-clock
    based: a paused run (SIGSTOP) counts its pause."""
    segments = campaign.progress_segments(Path(log).read_text())
    total = sum(s for s, _ in segments)
    if total <= 0:
        return float("nan"), 0.0
    return sum(s * c for s, c in segments) / total, total


def cpu_cost(cpu_log):
    """CPU seconds per simulated second over the invocations run_case.py measured (its
    cpu.txt: one line `cpu_s simulated_s` each, the run's processes' user + system
    time): pauses and other processes' load do not count. NaN without any."""
    rows = [list(map(float, line.split())) for line in cpu_log.read_text().splitlines()
            if len(line.split()) == 2] if cpu_log.exists() else []
    simulated = sum(r[1] for r in rows)
    return (sum(r[0] for r in rows) / simulated if simulated > 0 else float("nan"),
            simulated)


def fluid_profiles(pvd, start, bottom, height):
    """Channelling ratio and radial voidage over the bed (bottom < x < bottom + height),
    averaged over the fluid frames at t >= start. Cell values (the mean of their
    vertices), weighted by cell volume."""
    import pyvista as pv
    col = read_pvd(pvd).subset(start_time=start)
    ratios, outer_u, core_u, outer_s, core_s = [], [], [], [], []
    edges = np.linspace(0, campaign.RADIUS, RADIAL_BINS + 1)
    eps_sum = np.zeros(RADIAL_BINS)
    uax_sum = np.zeros(RADIAL_BINS)
    vol_sum = np.zeros(RADIAL_BINS)
    for files in col.files:
        mesh = pv.merge([pv.read(str(f)) for f in files]) if len(files) > 1 else pv.read(
            str(files[0]))
        cells = mesh.point_data_to_cell_data()
        vol = mesh.compute_cell_sizes(length=False, area=False, volume=True)["Volume"]
        c = mesh.cell_centers().points
        r = np.hypot(c[:, 1], c[:, 2])
        inside = (c[:, 0] > bottom) & (c[:, 0] < bottom + height)
        u = cells.cell_data["velocity"][:, 0]
        eps = cells.cell_data["void_fraction"]
        outer = inside & (r > RING * campaign.RADIUS)
        core = inside & (r <= RING * campaign.RADIUS)
        uo = np.sum(u[outer] * vol[outer]) / np.sum(vol[outer])
        uc = np.sum(u[core] * vol[core]) / np.sum(vol[core])
        # The superficial velocity eps u: the share of the flow rate each region carries.
        so = np.sum(eps[outer] * u[outer] * vol[outer]) / np.sum(vol[outer])
        sc = np.sum(eps[core] * u[core] * vol[core]) / np.sum(vol[core])
        outer_u.append(uo)
        core_u.append(uc)
        outer_s.append(so)
        core_s.append(sc)
        ratios.append(uo / uc)
        b = np.clip(np.digitize(r, edges) - 1, 0, RADIAL_BINS - 1)
        for k in range(RADIAL_BINS):
            s = inside & (b == k)
            eps_sum[k] += np.sum(eps[s] * vol[s])
            uax_sum[k] += np.sum(u[s] * vol[s])
            vol_sum[k] += np.sum(vol[s])
    with np.errstate(invalid="ignore"):
        profile = {"r_m": 0.5 * (edges[1:] + edges[:-1]), "eps": eps_sum / vol_sum,
                   "u_x_m_s": uax_sum / vol_sum}
    return {"frames": len(col), "ratio": float(np.mean(outer_u) / np.mean(core_u))
            if ratios else float("nan"), "ratio_std": float(np.std(ratios)) if ratios
            else float("nan"), "u_outer": float(np.mean(outer_u)) if ratios else
            float("nan"), "u_core": float(np.mean(core_u)) if ratios else float("nan"),
            "ratio_superficial": float(np.mean(outer_s) / np.mean(core_s)) if ratios
            else float("nan"), "profile": profile}


def particle_support(pvd, start, particle):
    """What carries the bed, averaged over the particle frames at t >= start:
    share = sum over particles of (fluid force - buoyancy) along +x, over their buoyant
    weight sum (rho_p - rho_f) V_p g. 1 when the flow carries the whole bed; below 1 by the
    share that the distributor and the walls carry. The pressure drop times the section,
    over the same weight, differs from it by what the fluid's own momentum balance does
    not return (model A: -eps grad p against the particles' -V_p grad p)."""
    import pyvista as pv
    col = read_pvd(pvd).subset(start_time=start)
    shares = []
    # The solids' circulation: the mean axial particle velocity in each 1 cm ring and
    # the ring's share of the particles (a gulf stream rises in the core and falls at
    # the wall; its net flux, sum of share x velocity, is zero in a steady bed).
    edges = np.linspace(0, campaign.RADIUS, RADIAL_BINS + 1)
    v_sum, n_ring = np.zeros(RADIAL_BINS), np.zeros(RADIAL_BINS)
    for files in col.files:
        fx, w = 0.0, 0.0
        for f in files:
            m = pv.read(str(f))
            if m.n_points == 0:
                continue
            x = np.asarray(m.points)
            b = np.clip(np.digitize(np.hypot(x[:, 1], x[:, 2]), edges) - 1, 0,
                        RADIAL_BINS - 1)
            v_sum += np.bincount(b, weights=m.point_data["velocity"][:, 0],
                                 minlength=RADIAL_BINS)
            n_ring += np.bincount(b, minlength=RADIAL_BINS)
            d = np.asarray(m.point_data["diameter"])
            fx += float(np.sum(m.point_data["fluid_force"][:, 0]
                               - m.point_data["buoyancy_force"][:, 0]))
            w += float(np.sum((particle.density - campaign.RHO_F) * math.pi * d**3 / 6
                              * campaign.G))
        if w > 0:
            shares.append(fx / w)
    with np.errstate(invalid="ignore"):
        v_ring = v_sum / n_ring
        ring_share = n_ring / np.sum(n_ring)
    return {"frames": len(shares), "share": float(np.mean(shares)) if shares else
            float("nan"), "share_std": float(np.std(shares)) if shares else float("nan"),
            "v_p_x_core_m_s": float(v_ring[0]), "v_p_x_wall_m_s": float(v_ring[-1]),
            "profile": {"v_p_x_m_s": v_ring, "particle_share": ring_share}}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", choices=sorted(campaign.RUNS_BY_NAME))
    p.add_argument("--run-dir", type=Path)
    p.add_argument("--window", type=float)
    p.add_argument("--min-transient", type=float, default=0.5)
    p.add_argument("--no-frames", action="store_true", help="skip the .vtu analysis")
    p.add_argument("--series-from-doc", action="store_true",
                   help="the committed time series, for a run whose folder is gone")
    a = p.parse_args(argv)
    run = campaign.RUNS_BY_NAME[a.run]
    pt = run.particle
    out = (a.run_dir or RUNS_HOME / run.name) / f"output-{run.name}"
    dest = ROOT / "doc/validation" / run.name
    previous = read_previous_summary(dest / "summary_row.json")
    if a.series_from_doc:
        if not previous:
            raise SystemExit(f"{dest / 'summary_row.json'}: --series-from-doc needs the "
                             "run's last summary (its cost)")
        a.no_frames = True
        s = read_series(dest / "time_series.csv")
    else:
        s = read_series(out / f"{run.name}_time_series.csv")
    t = s["time"]
    t_end = float(t[-1])
    window = min(a.window or pt.average_window, 0.5 * t_end)
    st = find_pseudo_steady_state(t, s["bed_voidage"], window=window)
    t_steady = st.time if st.reached else float("nan")
    first = max(t_steady if st.reached else t_end - window, a.min_transient)
    eps_h = 1 - pt.volume / (campaign.AREA_MESH * s["bed_height_m"])
    # The averaging window: the earliest start from the thesis's entry on whose window
    # to the end is at least the particle's averaging time, whose height voidage drifts
    # by at most MAX_DRIFT_EPS (the noisy pressure-slope voidage enters its band while
    # the bed still contracts), whose pressure-slope voidage shows no resolved trend
    # beyond it (a U-shaped height hides one), and whose beginning and end agree (a V
    # inside the window fits a line). The same search on the series one
    # confirmation interval shorter must succeed too, so that one lucky fit does not
    # end a run.
    eps = s["bed_voidage"]
    found = pseudo_steady_start(t, eps_h, eps, first, pt.average_window,
                                campaign.MAX_DRIFT_EPS)
    shorter = t <= t_end - campaign.CONFIRM_S + 1e-9
    confirmed = math.isfinite(pseudo_steady_start(t[shorter], eps_h[shorter],
                                                  eps[shorter], first, pt.average_window,
                                                  campaign.MAX_DRIFT_EPS))
    start = found if math.isfinite(found) else first
    sel = t >= start - 1e-12
    dp_b = batch_means(t, s["pressure_drop_Pa"], start)
    eps_b = batch_means(t, s["bed_voidage"], start)
    drift_eps = drift(t, eps_h, start)
    eps_trend = trend(t, eps, start)
    eps_residuals = residual_correlation(t, eps, start)
    support = float(np.mean(s["fluid_carries_N"][sel] / s["buoyant_weight_N"][sel]))
    averaged = st.reached and math.isfinite(found) and confirmed
    pred = campaign.prediction(run, ROOT / "doc/validation/predictions.csv")
    if a.series_from_doc:
        pe = previous["extra"]
        c, simulated = previous["row"]["core_s_per_sim_s"], pe.get("simulated_s_in_log")
        cost_source = pe.get("cost_source", "wall")
        simulated_cpu = pe.get("simulated_s_cpu_measured", 0.0)
    else:
        c, simulated = cost(out / "log.txt")
        c_cpu, simulated_cpu = cpu_cost(out / "cpu.txt")
        cost_source = "wall"
        if math.isfinite(c_cpu):
            c, cost_source = c_cpu, "cpu"
    row = {
        "run": run.name, "particle": pt.name, "U_m_s": run.U, "drag": run.drag,
        "lift": "on" if run.lift else "off",
        "dp_Pa": float(np.mean(s["pressure_drop_Pa"][sel])),
        "dp_std_Pa": float(np.std(s["pressure_drop_Pa"][sel])),
        "dp_expected_Pa": pt.buoyant_weight_per_area(campaign.AREA_MESH),
        "eps": float(np.mean(s["bed_voidage"][sel])),
        "eps_std": float(np.std(s["bed_voidage"][sel])),
        "eps_drag_balance": float(pred[f"eps_{run.drag}"]),
        "eps_rz_k": float(pred["eps_rz"]), "eps_rz_k1": float(pred["eps_rz_k1"]),
        "t_steady_s": t_steady, "t_end_s": t_end, "core_s_per_sim_s": c,
        "dp_sem_Pa": dp_b.sem, "eps_sem": eps_b.sem, "drift_eps_per_s": drift_eps,
        "support_fluid": support, "state": "averaged" if averaged else "running",
    }
    extra = {"average_from_s": start, "thesis_entry_s": first, "window_s": window,
             "drift_free_confirmed": bool(confirmed),
             "eps_trend_change": eps_trend.change,
             "eps_trend_change_se": eps_trend.slope_se * eps_trend.duration,
             "eps_residual_durbin_watson": eps_residuals.durbin_watson,
             "eps_residual_max": eps_residuals.max_residual,
             "averaged_s": t_end - start, "batch_length_s": eps_b.batch_length,
             "dp_expected_circle_Pa": pt.buoyant_weight_per_area(campaign.AREA_CIRCLE),
             "bed_height_m": float(np.mean(s["bed_height_m"][sel])),
             "bed_height_std_m": float(np.std(s["bed_height_m"][sel])),
             "eps_from_height": 1 - pt.volume / (campaign.AREA_MESH *
                                                 float(np.mean(s["bed_height_m"][sel]))),
             "simulated_s_in_log": simulated, "cost_source": cost_source,
             "simulated_s_cpu_measured": simulated_cpu}
    if a.series_from_doc:
        pe = previous["extra"]
        # The height test alone, on the same committed series: where it finds the same
        # start, the pressure-slope trend test moves nothing (a start found on the full
        # series may differ by the sampling alone).
        height_only = drift_free_start(t, eps_h, first, pt.average_window,
                                       campaign.MAX_DRIFT_EPS)
        if previous["row"]["state"] == row["state"] and height_only == found:
            # The protocol keeps the window: keep its statistics, taken from every fluid
            # step (the committed series' every 10th step aliases the fast pressure
            # fluctuations), and add the trend the new test looked at.
            row = previous["row"]
            extra = dict(pe, eps_trend_change=extra["eps_trend_change"],
                         eps_trend_change_se=extra["eps_trend_change_se"],
                         eps_residual_durbin_watson=extra["eps_residual_durbin_watson"],
                         eps_residual_max=extra["eps_residual_max"],
                         trend_series="doc/validation time_series.csv")
        else:
            extra["series"] = "doc/validation time_series.csv (every 10th fluid step)"
    dest.mkdir(parents=True, exist_ok=True)
    if a.no_frames:
        extra.update(frame_results(previous))
    else:
        extra["frames_from_s"] = start
        fluid_pvd = out / f"{run.name}.pvd"
        if fluid_pvd.exists():
            fp = fluid_profiles(fluid_pvd, start, campaign.DISTRIBUTOR_X,
                                extra["bed_height_m"])
            prof = fp.pop("profile")
            extra["channelling"] = fp
            with open(dest / "radial_profile.csv", "w") as f:
                w = csv.writer(f, lineterminator="\n")
                w.writerow(["r_m", "eps", "u_x_m_s"])
                for k in range(RADIAL_BINS):
                    w.writerow([f"{prof['r_m'][k]:.5f}", f"{prof['eps'][k]:.5f}",
                                f"{prof['u_x_m_s'][k]:.5f}"])
        part_pvd = out / f"{run.name}_particles.pvd"
        if part_pvd.exists():
            if run.U == MIXING_U and run.particle is campaign.ALUMINA:
                # Issue 20: mixing at 0.157033 m/s, from the averaging window's start
                # (the pseudo-steady state) to the run's end, H_C the column's height.
                from eunoe_post.mixing_indices import analyse_mixing, write_mixing_outputs
                mix = analyse_mixing(part_pvd, start, run.U, campaign.COLUMN_HEIGHT,
                                     show_progress=False)
                write_mixing_outputs(mix, dest)
                extra["mixing_flows_through"] = float(
                    (t_end - start) * run.U / campaign.COLUMN_HEIGHT)
            ps = particle_support(part_pvd, start, pt)
            pp = ps.pop("profile")
            extra["fluid_support"] = ps
            if fluid_pvd.exists():
                with open(dest / "radial_profile.csv", "w") as f:
                    w = csv.writer(f, lineterminator="\n")
                    w.writerow(["r_m", "eps", "u_x_m_s", "v_p_x_m_s", "particle_share"])
                    for k in range(RADIAL_BINS):
                        w.writerow([f"{prof['r_m'][k]:.5f}", f"{prof['eps'][k]:.5f}",
                                    f"{prof['u_x_m_s'][k]:.5f}",
                                    f"{pp['v_p_x_m_s'][k]:.5f}",
                                    f"{pp['particle_share'][k]:.5f}"])
    # The time series, every 10th fluid step (0.01 s), for the plots.
    if not a.series_from_doc:
        write_atomically(dest / "time_series.csv", lambda f: write_series(f, s))
    write_atomically(dest / "summary_row.json",
                     lambda f: json.dump({"row": row, "extra": extra}, f, indent=1))
    print(json.dumps({"row": row, "extra": extra}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
