"""``eunoe-post`` command line: sub-commands ``bed`` and ``mixing``.

Bad input ends with a message naming the file or option and what is allowed, and exit
status 2 (as the C++ applications do for a bad parameter file)."""

from __future__ import annotations

import argparse
import math
import sys

from .commands import bed, mixing
from .io import FormatError


def _positive(name):
    def parse(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
        if not v > 0 or not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} must be a finite number > 0, got {text}")
        return v
    return parse


def _components(text):
    return [c.strip() for c in text.split(",") if c.strip()]


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="eunoe-post",
        description="Post-processing of Eunoe CFD-DEM output (.pvd/.vtu): 'bed' for the pressure drop, "
                    "pressure profile, bed voidage and pseudo-steady state (thesis 6.4-6.5), 'mixing' for "
                    "the NNM and Doucet mixing indices (thesis 7.4-7.5). 'eunoe-post COMMAND --help' "
                    "lists each one's options.")
    sub = p.add_subparsers(dest="command", required=True, metavar="{bed,mixing}")

    b = sub.add_parser("bed", help="pressure drop and profile, bed voidage, pseudo-steady state",
                       description="Total pressure drop against time and Eq. 6.35, the pressure profile "
                                   "along the axis, the voidage from its slope (Eq. 6.37, fitted below "
                                   "--fraction of the analytic drop) and from the bed height (Eq. 6.36), "
                                   "and the pseudo-steady state (thesis 6.5).")
    src = b.add_argument_group("input")
    src.add_argument("--fluid", metavar="PVD", help="fluid collection <output name>.pvd (pressure field)")
    src.add_argument("--axial-table", metavar="DAT", help="<output name>_axial_pressure.dat of eunoe-fluid")
    src.add_argument("--particles", metavar="PVD", help="<output name>_particles.pvd of eunoe-particles")
    phys = b.add_argument_group("physical data")
    phys.add_argument("--particle-density", type=_positive("--particle-density"), required=True,
                      help="rho_p, kg/m^3")
    phys.add_argument("--fluid-density", type=_positive("--fluid-density"), help="rho_f, kg/m^3")
    phys.add_argument("--density", type=_positive("--density"),
                      help="the pressure is kinematic (p/rho): multiply by this density (kg/m^3); also rho_f "
                           "if --fluid-density is not given")
    phys.add_argument("--area", type=_positive("--area"), help="cross-section A_b, m^2")
    phys.add_argument("--column-diameter", type=_positive("--column-diameter"), help="A_b = pi D^2/4, D in m")
    phys.add_argument("--particle-mass", type=_positive("--particle-mass"),
                      help="M_p, kg (default: from the first particle frame)")
    phys.add_argument("--gravity", type=_positive("--gravity"), default=9.81, help="|g|, m/s^2 (9.81)")
    geo = b.add_argument_group("profile and fit")
    geo.add_argument("--axis", choices=("x", "y", "z"), default="x", help="column axis (x, as in the thesis)")
    geo.add_argument("--stations", type=int, default=50, help="planes for the profile from --fluid (50)")
    geo.add_argument("--axial-min", type=float, help="lowest station (default: the domain's bottom)")
    geo.add_argument("--axial-max", type=float, help="highest station (default: the domain's top)")
    geo.add_argument("--fraction", type=float, default=0.9,
                     help="fit the profile below this fraction of the analytic drop (0.9, Appendix C.2)")
    geo.add_argument("--bed-bottom", type=float,
                     help="axial position of the bed's floor (default: lowest particle of the first frame)")
    geo.add_argument("--height-method", default="mean",
                     help="bed height: mean (2 <h>), top (highest particle) or a quantile in (0,1)")
    st = b.add_argument_group("pseudo-steady state")
    st.add_argument("--window", type=_positive("--window"), default=5.0,
                    help="the final window whose mean defines the steady state, s (5)")
    st.add_argument("--band", type=_positive("--band"),
                    help="half-width of the band around that mean (default: --n-sigma standard deviations)")
    st.add_argument("--n-sigma", type=_positive("--n-sigma"), default=3.0, help="see --band (3)")
    st.add_argument("--delay", type=float, default=0.0,
                    help="start the averages this long after the steady state is reached, s (0; the thesis used 5)")
    _common(b, "eunoe-post-bed")

    m = sub.add_parser("mixing", help="NNM and Doucet mixing indices against flows-through",
                       description="Nearest Neighbours Method split in r, theta, z (Eq. 7.22-7.23) and "
                                   "Doucet's index (Eq. 7.24) from --reference-time on, against "
                                   "N_flows (Eq. 7.25); times to 70/80/90/95 %% and the principal component "
                                   "(thesis 7.5.3).")
    m.add_argument("--particles", metavar="PVD", required=True, help="<output name>_particles.pvd")
    m.add_argument("--reference-time", type=float, required=True, help="t0, s (the output nearest to it is used)")
    m.add_argument("--inlet-velocity", type=_positive("--inlet-velocity"), required=True, help="U, m/s")
    m.add_argument("--column-height", type=_positive("--column-height"), required=True, help="H_C, m")
    m.add_argument("--axis", choices=("x", "y", "z"), default="x", help="column axis (x, as in the thesis)")
    m.add_argument("--neighbours", type=int, default=15, help="nearest neighbours of the NNM (15)")
    m.add_argument("--doucet-coordinates", choices=("cylindrical", "cartesian"), default="cylindrical")
    m.add_argument("--doucet-components", type=_components,
                   help="comma-separated subset, e.g. r,theta (default: all three)")
    _common(m, "eunoe-post-mixing")
    return p


def _common(p: argparse.ArgumentParser, default_out: str) -> None:
    p.add_argument("--every", type=int, default=1, help="use every N-th output (1)")
    p.add_argument("-o", "--output-dir", default=default_out, help=f"where to write (./{default_out})")
    p.add_argument("--no-plots", action="store_true", help="write no PNG")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")


def _fmt(x: float) -> str:
    return "never" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.4g}"


def _report_bed(res, out) -> None:
    drop = "n/a (no fluid density)" if math.isnan(res.analytic_drop) else f"{res.analytic_drop:.6g} Pa"
    print(f"particle mass M_p = {res.particle_mass:.6g} kg; analytic -Delta p (Eq. 6.35) = {drop}")
    ss = res.steady_state
    if ss is not None:
        if ss.reached:
            print(f"pseudo-steady state ({res.steady_state_of}): t = {ss.time:.4g} s "
                  f"(band {ss.window_mean:.5g} +- {ss.band:.3g})")
        else:
            print(f"pseudo-steady state ({res.steady_state_of}): not reached")
    for name, s in res.statistics.items():
        print(f"  {name:15s} mean {s.mean:.6g}  std {s.std:.3g}  ({s.n} outputs from t = {s.start:.4g} s)")
    print(f"written to {out}")


def _report_mixing(res, out) -> None:
    print(f"reference time t0 = {res.reference_time:g} s, {res.n_particles[0]} particles, "
          f"{len(res.times)} outputs, N_flows up to {res.n_flows[-1]:.4g}")
    print("N_flows to reach   70%     80%     90%     95%")
    for k, d in res.times_to_mix.items():
        print(f"  {k:14s} " + " ".join(f"{_fmt(v):>7s}" for v in d.values()))
    if res.doucet_principal:
        print(f"principal (slowest) component, Doucet frequency rule: {res.doucet_principal[0]} "
              f"(counts {res.doucet_principal[1]})")
    if res.nnm_principal:
        vals = {k: _fmt(v) for k, v in res.nnm_principal[2].items()}
        print(f"principal (slowest) component, NNM ({res.nnm_principal[1]}): {res.nnm_principal[0]} {vals}")
    print(f"written to {out}")


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "bed":
            res = bed(particle_density=args.particle_density, area=args.area,
                      column_diameter=args.column_diameter, fluid=args.fluid, axial_table=args.axial_table,
                      particles=args.particles, fluid_density=args.fluid_density, density=args.density,
                      particle_mass=args.particle_mass, gravity=args.gravity, axis=args.axis,
                      stations=args.stations, axial_min=args.axial_min, axial_max=args.axial_max,
                      fraction=args.fraction, window=args.window, band=args.band, n_sigma=args.n_sigma,
                      delay=args.delay, bed_bottom=args.bed_bottom, height_method=args.height_method,
                      every=args.every, output_dir=args.output_dir, plots=not args.no_plots,
                      show_progress=not args.quiet)
            _report_bed(res, args.output_dir)
        else:
            res = mixing(particles=args.particles, reference_time=args.reference_time,
                         inlet_velocity=args.inlet_velocity, column_height=args.column_height,
                         axis=args.axis, neighbours=args.neighbours,
                         doucet_coordinates=args.doucet_coordinates,
                         doucet_components=args.doucet_components, every=args.every,
                         output_dir=args.output_dir, plots=not args.no_plots, show_progress=not args.quiet)
            _report_mixing(res, args.output_dir)
    except (FormatError, ValueError) as err:
        print(f"eunoe-post {args.command}: error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
