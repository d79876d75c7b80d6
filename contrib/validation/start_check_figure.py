#!/usr/bin/env python3
"""The start check seen over time: a packed run against its spread twin.

    start_check_figure.py [packed run]   (default alginate-U0.0106-packed)

The start check (campaign.start_check) compares two averaged voidages. While the packed
run still moves, or when the two disagree, what matters is why: this draws both runs
from their committed files in doc/validation/<run>/ (time_series.csv, and slip_history.csv
with slip_continuation.csv, or else slip.csv, from slip_deficit.py where one exists) into
doc/validation/start_check_<packed run>.png:

- the bed height;
- the reported voidage (the pressure slope, 0.5 s means), the particles' mean void
  fraction eps_p, and the drag balance at the slip they see, U_eff (slip_deficit.py):
  a bed that follows the balance at U_eff is held where it is by its flow pattern, not
  by friction or a jammed packing;
- U_eff / U and the particles' mean axial velocity in the core (r < 0.5 R) and at the
  wall (r > 0.8 R): the solids' circulation, which makes the flow bypass the particles.
"""

import argparse
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402
from slip_deficit import drag_balance  # noqa: E402

DOC = HERE.parent.parent / "doc/validation"


def block_means(t, y, length):
    """Means of @p y over consecutive blocks of @p length seconds of @p t (NaNs left
    out), at the blocks' centres; blocks without a finite value are dropped."""
    edges = np.arange(np.floor(t[0]), t[-1] + length, length)
    centres, means = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        m = (t >= a) & (t < b) & np.isfinite(y)
        if m.any():
            centres.append(0.5 * (a + b))
            means.append(y[m].mean())
    return np.array(centres), np.array(means)


def slip_rows(folder):
    """slip_deficit.py's rows for the figure: slip_history.csv (from the run's start,
    kept beside the window's slip.csv) followed by slip_continuation.csv's later rows
    (a run that went on past an earlier window), or else slip.csv; None when there is
    none. Rows of the continuation at or before the history's last time are left out,
    so that time increases."""
    history = folder / "slip_history.csv"
    if not history.exists():
        single = folder / "slip.csv"
        return np.genfromtxt(single, delimiter=",", names=True) if single.exists() else None
    rows = np.atleast_1d(np.genfromtxt(history, delimiter=",", names=True))
    more = folder / "slip_continuation.csv"
    if more.exists():
        later = np.atleast_1d(np.genfromtxt(more, delimiter=",", names=True))
        later = later[later["time"] > rows["time"][-1]]
        rows = np.concatenate([rows, later[list(rows.dtype.names)]])
    return rows


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("packed", nargs="?", default="alginate-U0.0106-packed",
                   choices=sorted(r.name for r in campaign.RUNS if r.start == "packed"))
    a = p.parse_args(argv)
    spread = a.packed[:-len("-packed")]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for name, colour in ((a.packed, "C0"), (spread, "C1")):
        run = campaign.RUNS_BY_NAME[name]
        ts = DOC / name / "time_series.csv"
        if not ts.exists():
            raise SystemExit(f"{ts}: missing (analyse the run first)")
        s = np.genfromtxt(ts, delimiter=",", names=True)
        axes[0].plot(s["time"], s["bed_height_m"], color=colour, lw=1, label=name)
        tc, eps = block_means(s["time"], s["bed_voidage"], 0.5)
        axes[1].plot(tc, eps, color=colour, lw=1,
                     label=f"{name}: pressure slope, 0.5 s means")
        f = slip_rows(DOC / name)
        if f is None:
            continue
        axes[1].plot(f["time"], f["eps_p"], color=colour, ls="--", lw=1,
                     label=f"{name}: particles' mean void fraction")
        balance = [drag_balance(run.drag, u, run.particle) for u in f["U_eff"]]
        axes[1].plot(f["time"], balance, color=colour, ls=":", marker=".", ms=3,
                     label=f"{name}: drag balance at U_eff")
        axes[2].plot(f["time"], f["U_eff"] / run.U, color=colour, lw=1.5,
                     label=f"{name}: U_eff / U")
        axes[2].plot(f["time"], f["core_solids_p"] / run.U, color=colour, ls="--",
                     lw=1, label=f"{name}: core particles' axial velocity / U")
        axes[2].plot(f["time"], f["outer_solids_p"] / run.U, color=colour, ls=":",
                     lw=1, label=f"{name}: wall particles' axial velocity / U")
    axes[0].set_ylabel("bed height (m)")
    axes[1].set_ylabel("voidage")
    axes[2].set_ylabel("velocity / U")
    axes[2].set_xlabel("t (s)")
    axes[2].axhline(0, color="k", lw=0.5)
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    fig.tight_layout()
    out = DOC / f"start_check_{a.packed}.png"
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
