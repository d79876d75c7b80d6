#!/usr/bin/env python3
"""Bed voidage against U/U_0 on log-log axes, one panel per particle (as thesis Fig. 5.3),
from the CSV written by eunoe-bed-expansion.

    python3 contrib/bed_expansion/plot_bed_expansion.py bed-expansion.csv [-o plot.png]

Needs numpy and matplotlib (scripts/install-python-dependencies.sh, or the .venv).
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import FormatStrFormatter, LogLocator, NullFormatter  # noqa: E402

# CSV column -> legend label, line style.
METHODS = [
    ("eps_rz", "R-Z, k of Eq. 5.4", "k-"),
    ("eps_rz_k1", "R-Z, k = 1", "k--"),
    ("eps_rong", "drag balance, Rong", "C0-o"),
    ("eps_difelice", "drag balance, Di Felice", "C1-s"),
    ("eps_beetstra", "drag balance, Beetstra", "C2-^"),
    ("eps_gidaspow", "drag balance, Gidaspow", "C3-v"),
]


def read(path):
    """Rows grouped by particle, in file order."""
    groups = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            groups.setdefault(row["particle"], []).append(row)
    return groups


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("-o", "--output", default="bed-expansion.png")
    args = ap.parse_args()
    groups = read(args.csv)
    n = len(groups)
    cols = min(4, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.0 * cols, 3.4 * rows), squeeze=False)
    for ax, (name, data) in zip(axes.flat, groups.items()):
        x = np.array([float(r["U_over_U0"]) for r in data])
        for col, label, style in METHODS:
            if col not in data[0]:
                continue
            y = np.array([float(r[col]) for r in data])
            ok = np.isfinite(y)
            ax.loglog(x[ok], y[ok], style, ms=3.5, lw=1.1, label=label)
        ax.set_title(name, fontsize=10)
        ax.set_xlabel("U / U$_0$")
        ax.set_ylabel("bed voidage $\\varepsilon$")
        # Ranges are narrower than a decade: label 1-2-3-5 (x) and every tenth (y).
        ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 1.5, 2.0, 3.0, 5.0)))
        ax.yaxis.set_major_locator(LogLocator(base=10, subs=tuple(range(1, 10))))
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_formatter(FormatStrFormatter("%g"))
            axis.set_minor_formatter(NullFormatter())
        ax.grid(True, which="both", lw=0.3, alpha=0.6)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    if n < rows * cols:
        list(axes.flat)[-1].legend(handles, labels, loc="center", fontsize=9)
    else:
        fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=9)
    fig.tight_layout()
    fig.savefig(args.output, dpi=130)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
