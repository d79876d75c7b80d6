"""PNG plots of the bed analysis: p(z) per output time, eps(t), Delta p(t)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .analysis import BedResult  # noqa: E402


def _steady_line(ax, res: BedResult) -> None:
    if res.steady_state is not None and res.steady_state.reached:
        ax.axvline(res.steady_state.time, color="0.4", ls=":", lw=1, label="pseudo-steady state")


def plot_bed(res: BedResult, out_dir: str | Path) -> list[Path]:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    if res.profiles is not None:
        fig, ax = plt.subplots(figsize=(6, 4.5))
        times = res.profiles.times
        cmap = plt.get_cmap("viridis")
        norm = matplotlib.colors.Normalize(times.min(), times.max() if times.max() > times.min() else times.min() + 1)
        for k, t in enumerate(times):
            ax.plot(res.heights, res.drop[k], color=cmap(norm(t)), lw=1)
        ax.axhline(res.analytic_drop, color="k", ls="--", lw=1, label=r"$-\Delta p$ Eq. 6.35")
        ax.axhline(res.fits[-1].threshold, color="C3", ls=":", lw=1, label="fit limit")
        sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
        fig.colorbar(sm, ax=ax, label="time (s)")
        ax.set_xlabel("height above the lowest station (m)")
        ax.set_ylabel(r"$p(z_0) - p(z)$ (Pa)")
        ax.set_title("pressure profile per output time")
        ax.legend(loc="lower right")
        fig.tight_layout()
        path = out / "bed_pressure_profiles.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(times, res.total_drop, "o-", ms=3, label="simulation")
        ax.axhline(res.analytic_drop, color="k", ls="--", label=f"Eq. 6.35: {res.analytic_drop:.5g} Pa")
        _steady_line(ax, res)
        ax.set_xlabel("time (s)")
        ax.set_ylabel(r"$-\Delta p$ (Pa)")
        ax.set_title("total pressure drop")
        ax.legend()
        fig.tight_layout()
        path = out / "bed_pressure_drop.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    fig, ax = plt.subplots(figsize=(6, 4))
    if res.voidage_slope is not None:
        ax.plot(res.profiles.times, res.voidage_slope, "o-", ms=3, label="pressure slope (Eq. 6.37)")
    if res.particles is not None:
        ax.plot(res.particles.times, res.particles.voidage, "s-", ms=3, label="bed height (Eq. 6.36)")
    _steady_line(ax, res)
    ss = res.steady_state
    if ss is not None and np.isfinite(ss.window_mean):
        ax.axhspan(ss.window_mean - ss.band, ss.window_mean + ss.band, color="C2", alpha=0.15,
                   label="band around the last-window mean")
    ax.set_xlabel("time (s)")
    ax.set_ylabel(r"bed voidage $\bar\varepsilon_f$")
    ax.set_title("bed voidage")
    ax.legend()
    fig.tight_layout()
    path = out / "bed_voidage.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)
    return written
