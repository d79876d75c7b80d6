#!/usr/bin/env python3
"""Collects the analysed runs (analyse_run.py) into doc/validation/summary.csv and draws
the campaign's plots (PNG in doc/validation/):

- voidage.png: bed voidage against U/U_0, the runs with their standard deviation, and the
  drag-balance and Richardson-Zaki curves (thesis Fig. 6.9);
- pressure_drop.png: the pressure drop against time of every run, with its buoyant
  weight per unit area (thesis Fig. 6.7);
- radial_profiles.png: radial voidage, axial fluid velocity and mean axial particle
  velocity (the solids' circulation) in the bed, with and without lift;
- start_check.csv: issue 20's start check, the packed run's voidage against its spread
  twin's (campaign.start_check);
- mixing.png: the NNM and Doucet indices against the number of flows-through, where a run
  has doc/validation/<run>/mixing.csv (eunoe-post mixing).
"""

import csv
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402
from analyse_run import SUMMARY_COLUMNS  # noqa: E402

ROOT = HERE.parent.parent
DOC = ROOT / "doc/validation"


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def finish(fig, axes, xlabel, ylabel, name):
    """Labels, legend and grid on @p axes; saves @p fig as doc/validation/@p name."""
    import matplotlib.pyplot as plt
    for ax in axes:
        ax.set_xlabel(xlabel)
        if ylabel:
            ax.set_ylabel(ylabel)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(DOC / name, dpi=120)
    plt.close(fig)


MARKERS = {"rong": "o", "difelice": "s", "beetstra": "^", "gidaspow": "D",
           "gidaspow_lethe": "v"}
LAW_CURVES = (("rong", "drag balance, Rong", "-"),
              ("difelice", "drag balance, Di Felice", "--"),
              ("beetstra", "drag balance, Beetstra", "-."),
              ("gidaspow", "drag balance, Gidaspow", ":"),
              ("gidaspow_lethe", "drag balance, Gidaspow / eps (Lethe)", (0, (1, 3))))
# The thesis's pressure drops from its inputs, over the column's circle (Chapter 6).
THESIS_DP_PA = {"alumina": "3607 Pa", "alginate": "43.0 Pa, 1.1 kg"}
# The drag-law comparison (thesis Fig. 6.12) is at this inlet velocity (alumina).
DRAG_LAW_U = 0.122


def eps_at_slip(run):
    """The drag balance at the slip the particles see (slip_deficit.py), or None."""
    slip = DOC / run / "slip_summary.json"
    return json.loads(slip.read_text()).get("eps_db_Ueff") if slip.exists() else None


def plot_voidage(rows, curves):
    """voidage.png: bed voidage against U/U_0 for each particle (thesis Fig. 6.9) with the
    drag-balance and Richardson-Zaki curves, and the drag laws at DRAG_LAW_U (Fig. 6.12).
    Filled markers: averaged runs; hollow: not yet averaged; blue: a packed start."""
    import matplotlib.pyplot as plt
    rows = [r for r in rows if np.isfinite(r["eps"])]
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.2),
                             gridspec_kw={"width_ratios": [1, 1, 0.8]})
    for ax, pt in zip(axes, (campaign.ALUMINA, campaign.ALGINATE)):
        c = [r for r in curves if r["particle"] == pt.name]
        x = np.array([float(r["U_over_U0"]) for r in c])
        for law, label, style in LAW_CURVES:
            ax.plot(x, [float(r[f"eps_{law}"]) for r in c], ls=style, lw=1.0, label=label)
        for key, label, style in (("eps_rz", "Richardson-Zaki, k (Eq. 5.4)", "-"),
                                  ("eps_rz_k1", "Richardson-Zaki, k = 1", "--")):
            ax.plot(x, [float(r[key]) for r in c], ls=style, lw=1.4, color="0.5",
                    label=label)
        for r in (r for r in rows if r["particle"] == pt.name):
            done = r["state"] == "averaged"
            packed = r["run"].endswith("-packed")
            color = "C0" if packed else ("k" if r["lift"] == "on" else "r")
            ax.errorbar(r["U_m_s"] / pt.terminal_velocity, r["eps"], yerr=r["eps_std"],
                        fmt=MARKERS[r["drag"]], color=color, ms=6,
                        mfc=color if done else "none", capsize=2,
                        label=f"Eunoe {r['drag']}, lift {r['lift']}"
                              + (", packed start" if packed else "")
                              + ("" if done else " (not yet averaged)"))
            e = eps_at_slip(r["run"])
            if e is not None:
                ax.plot(r["U_m_s"] / pt.terminal_velocity, e, "x", color="C3", ms=10,
                        mew=1.5, zorder=5, label="drag balance at the particles' slip U_eff")
        ax.set_xlabel("U / U_0")
        ax.set_ylabel("bed voidage")
        ax.set_title(f"{pt.name} ({pt.diameter * 1e3:.2f} mm, {pt.density:.0f} kg/m3)")
        ax.set_xlim(0.1, 0.4)
        ax.grid(alpha=0.3)
    # The drag laws side by side at one velocity: each law's balance, its run, and the
    # balance at the slip its particles see; Richardson-Zaki as horizontal lines.
    ax = axes[2]
    pt = campaign.ALUMINA
    c = next(r for r in read_csv(DOC / "predictions.csv")
             if r["particle"] == pt.name and abs(float(r["U_m_s"]) - DRAG_LAW_U) < 1e-6)
    for key, style in (("eps_rz", "-"), ("eps_rz_k1", "--")):
        ax.axhline(float(c[key]), ls=style, lw=1.4, color="0.5")
    for k, (law, label, _) in enumerate(LAW_CURVES):
        ax.plot(k, float(c[f"eps_{law}"]), "_", color=f"C{k}", ms=22, mew=2.5)
        for r in rows:
            if (r["particle"] == pt.name and r["drag"] == law and r["lift"] == "on"
                    and abs(r["U_m_s"] - DRAG_LAW_U) < 1e-6 and not r["run"].endswith("-packed")):
                done = r["state"] == "averaged"
                ax.errorbar(k, r["eps"], yerr=r["eps_std"], fmt=MARKERS[law], color="k",
                            ms=6, mfc="k" if done else "none", capsize=2)
                e = eps_at_slip(r["run"])
                if e is not None:
                    ax.plot(k, e, "x", color="C3", ms=10, mew=1.5, zorder=5)
    ax.set_xticks(range(len(LAW_CURVES)))
    ax.set_xticklabels(["Rong", "Di Felice", "Beetstra", "Gidaspow", "Gidaspow\n(Lethe)"])
    ax.set_xlim(-0.5, len(LAW_CURVES) - 0.5)
    ax.set_ylabel("bed voidage")
    ax.set_title(f"alumina, U = {DRAG_LAW_U} m/s: drag laws (Fig. 6.12)\n"
                 "bar: the law's drag balance; grey: Richardson-Zaki", fontsize=9)
    ax.grid(alpha=0.3)
    handles, labels = [], []
    for a in axes[:2]:
        for h, l in zip(*a.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=7.5, frameon=False)
    fig.tight_layout(rect=(0, 0.2, 1, 1))
    fig.savefig(DOC / "voidage.png", dpi=120)
    plt.close(fig)


def main():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = []
    for run in campaign.RUNS:
        j = DOC / run.name / "summary_row.json"
        if j.exists():
            rows.append(json.loads(j.read_text())["row"])
    with open(DOC / "summary.csv", "w") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(SUMMARY_COLUMNS)
        for r in rows:
            w.writerow([r[c] if isinstance(r[c], str) else f"{r[c]:.6g}"
                        for c in SUMMARY_COLUMNS])
    print(f"{DOC / 'summary.csv'}: {len(rows)} run(s)")
    checks = campaign.start_check(rows)
    if checks:
        with open(DOC / "start_check.csv", "w") as f:
            w = csv.writer(f, lineterminator="\n")
            keys = list(checks[0])
            w.writerow(keys)
            for c in checks:
                w.writerow([c[k] if isinstance(c[k], str) else f"{c[k]:.6g}" for k in keys])
        for c in checks:
            print(f"start check {c['packed']} - {c['spread']}: {c['difference']:+.4f} +- "
                  f"{c['difference_sem']:.4f} ({c['verdict']}, limit "
                  f"{campaign.START_CHECK_EPS})")
    # Eq. 6.38 over the averaged runs, against our predictions (the thesis's numbers are
    # against its experiments, which are not given as numbers).
    # One row per particle and start with averaged runs; `campaign` marks the start the
    # particle's campaign uses (campaign_starts: packed once its start check failed).
    chosen = campaign.campaign_starts(checks)
    rmse = [(name, r, r["start"] == chosen[name])
            for start in ("spread", "packed")
            for name, r in campaign.voidage_rmse(
                rows, {p: start for p in campaign.PARTICLES}).items()]
    with open(DOC / "rmse.csv", "w") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["particle", "start", "campaign", "runs", "velocities_m_s"]
                   + [f"rmse_vs_{k}" for k, _ in campaign.RMSE_REFERENCES]
                   + ["thesis_simulation_vs_experiment", "thesis_rz_vs_experiment"])
        for name, r, used in rmse:
            t = campaign.THESIS_RMSE[name]
            w.writerow([name, r["start"], "yes" if used else "no", r["runs"],
                        " ".join(f"{u:g}" for u in r["velocities"])]
                       + [f"{r[k]:.4f}" for k, _ in campaign.RMSE_REFERENCES]
                       + [t["simulation"], t["richardson_zaki"]])
            print(f"RMSE {name}, {r['start']} start{' (the campaign)' if used else ''}, "
                  f"over {r['runs']} run(s): drag balance "
                  f"{r['drag_balance']:.4f}, RZ(k) {r['rz_k']:.4f}, RZ(k=1) "
                  f"{r['rz_k1']:.4f} (thesis: simulation {t['simulation']}, RZ "
                  f"{t['richardson_zaki']}, both against experiment)")
    # The table of doc/validation.md (printed; the document adds the discussion).
    print("| run | state | averaged (s) | dp (Pa) +- SEM | dp / weight | fluid carries "
          "| eps +- SEM | drift (1/s) | eps trend over the window "
          "| batch residuals: DW (largest) | eps - drag balance "
          "| eps - RZ (k) | eps - RZ (k=1) "
          "| channelling (outer/core u) | core-s per s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for run in campaign.RUNS:
        j = DOC / run.name / "summary_row.json"
        if not j.exists():
            continue
        d = json.loads(j.read_text())
        r, x = d["row"], d["extra"]
        ch = x.get("channelling", {}).get("ratio", float("nan"))
        # The pressure-slope voidage's fitted change over the window, +- its standard
        # error from the batch means (analyse_run's trend test).
        tr = (f"{x['eps_trend_change']:+.4f} +- {x['eps_trend_change_se']:.4f}"
              if "eps_trend_change" in x else "")
        # The Durbin-Watson statistic of the batch means' residuals about that line
        # (d* = 1.317 for 10 batches at 5 %), and the largest residual.
        dw = (f"{x['eps_residual_durbin_watson']:.2f} ({x['eps_residual_max']:.4f})"
              if "eps_residual_durbin_watson" in x else "")
        # Two decimals fewer for the alumina's 3,600 Pa than for the alginate's 44 Pa.
        p = 0 if r["dp_Pa"] > 1000 else 2
        print(f"| {r['run']} | {r['state']} | {x['average_from_s']:.2f}-{r['t_end_s']:.2f} | "
              f"{r['dp_Pa']:.{p}f} +- {r['dp_sem_Pa']:.{p + 1}f} (std {r['dp_std_Pa']:.{p}f}) | "
              f"{r['dp_Pa'] / r['dp_expected_Pa']:.4f} | {r['support_fluid']:.4f} | "
              f"{r['eps']:.4f} +- {r['eps_sem']:.4f} (std {r['eps_std']:.4f}) | "
              f"{r['drift_eps_per_s']:+.4f} | {tr} | {dw} | "
              f"{r['eps'] - r['eps_drag_balance']:+.4f} | "
              f"{r['eps'] - r['eps_rz_k']:+.4f} | {r['eps'] - r['eps_rz_k1']:+.4f} | "
              f"{ch:.2f} | {r['core_s_per_sim_s']:.0f} |")

    plot_voidage(rows, read_csv(DOC / "curves.csv"))

    # Pressure drop against time: a panel per particle, so that the default colour
    # cycle (10 colours) never gives two runs of one panel the same colour.
    names = list(campaign.PARTICLES)
    fig, axes = plt.subplots(1, len(names), figsize=(13, 4.2))
    for ax, name in zip(axes, names):
        for run in campaign.RUNS:
            ts = DOC / run.name / "time_series.csv"
            if run.particle.name != name or not ts.exists():
                continue
            s = read_csv(ts)
            t = np.array([float(r["time"]) for r in s])
            dp = np.array([float(r["pressure_drop_Pa"]) for r in s])
            expected = run.particle.buoyant_weight_per_area(campaign.AREA_MESH)
            ax.plot(t, dp / expected, lw=0.8, label=run.name)
        ax.axhline(1.0, color="k", lw=1, label="buoyant weight / mesh section (Eq. 6.35)")
        ax.axhline(campaign.AREA_MESH / campaign.AREA_CIRCLE, color="k", ls=":", lw=1,
                   label="buoyant weight / circle (the thesis's basis: "
                   f"{THESIS_DP_PA[name]})")
        ax.set_ylim(0.8, 1.1)
        ax.set_title(name)
    finish(fig, axes, "t (s)", "pressure drop / buoyant weight per area",
           "pressure_drop.png")

    # Radial profiles: a row per particle (their velocities differ 20-fold).
    fig, axes = plt.subplots(len(names), 3, figsize=(14, 4 * len(names)), squeeze=False)
    any_profile = False
    for row, name in zip(axes, names):
        for run in campaign.RUNS:
            pr = DOC / run.name / "radial_profile.csv"
            if run.particle.name != name or not pr.exists():
                continue
            any_profile = True
            s = read_csv(pr)
            r = np.array([float(x["r_m"]) for x in s]) / campaign.RADIUS
            row[0].plot(r, [float(x["eps"]) for x in s], "o-", ms=3, label=run.name)
            row[1].plot(r, [float(x["u_x_m_s"]) for x in s], "o-", ms=3, label=run.name)
            if "v_p_x_m_s" in s[0]:
                row[2].plot(r, [float(x["v_p_x_m_s"]) for x in s], "o-", ms=3,
                            label=run.name)
        row[0].set_ylabel(f"{name}: void fraction (bed region)")
        row[1].set_ylabel(f"{name}: axial fluid velocity u_x (m/s)")
        row[2].set_ylabel(f"{name}: mean axial particle velocity (m/s)")
        row[2].axhline(0.0, color="0.6", lw=0.8)
        for ax in row:
            ax.axvline(0.8, color="0.6", lw=0.8)
    if any_profile:
        finish(fig, axes.ravel(), "r / R", None, "radial_profiles.png")
    else:
        plt.close(fig)

    # Mixing.
    mixing = [(run, DOC / run.name / "mixing.csv") for run in campaign.RUNS]
    mixing = [(run, m) for run, m in mixing if m.exists()]
    if mixing:
        fig, ax = plt.subplots(figsize=(7, 4))
        for run, m in mixing:
            s = read_csv(m)
            keys = [k for k in s[0] if k.startswith("nnm_") and "raw" not in k] + ["doucet"]
            n = np.array([float(r["n_flows"]) for r in s])
            for k in keys:
                ax.plot(n, [float(r[k]) for r in s], label=f"{run.name}: {k}")
        ax.axhline(0.9, color="0.5", ls=":", lw=1)
        finish(fig, [ax], "number of flows-through (U t / H, H = 1.0 m)", "mixing index",
               "mixing.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
