"""PNG plot of the mixing indices against flows-through (like thesis Fig. 7.5), with
Doucet's |w_t| components below (like Fig. 7.11c)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .analysis import MixingResult  # noqa: E402

LABELS = {"r": "r", "theta": r"\theta", "z": "z", "x": "x", "y": "y"}


def plot_mixing(res: MixingResult, out_dir: str | Path) -> list[Path]:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    fig, (ax, axw) = plt.subplots(2, 1, figsize=(6.5, 6), sharex=True,
                                  gridspec_kw={"height_ratios": [2.2, 1]})
    for s, v in res.nnm.items():
        ax.plot(res.n_flows, v, lw=1.4, label=f"NNM ${LABELS[s]}$")
    ax.plot(res.n_flows, res.doucet, "k", lw=1.8, label="Doucet")
    for lv in (0.7, 0.8, 0.9, 0.95):
        ax.axhline(lv, color="0.8", lw=0.6, zorder=0)
    ax.set_ylabel(r"mixing index $\bar M$")
    ax.set_ylim(-0.05, 1.1)
    ax.legend(loc="lower right", ncol=2)
    ax.set_title(f"mixing from t0 = {res.reference_time:g} s")
    for k, n in enumerate(res.doucet_names):
        axw.plot(res.n_flows, res.doucet_eigenvectors[:, k], lw=1.2, label=f"$|w_{{{LABELS[n]}}}|$")
    axw.set_xlabel(r"$N_{flows} = (t - t_0)\,U/H_C$")
    axw.set_ylabel("Doucet eigenvector")
    axw.set_ylim(-0.05, 1.05)
    axw.legend(loc="center right", ncol=len(res.doucet_names))
    fig.tight_layout()
    path = out / "mixing.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return [path]
