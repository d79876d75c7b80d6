"""Reads one rank count's coupled run and DEM-alone run of run.sh and prints the
breakdown, a `row ...` line (the RESULTS.md columns after the commit) and a
`summary ranks=<r> core_seconds_per_simulated_second=<x>` line.
usage: parse.py <coupled folder> <DEM folder or -> <ranks> <fluid steps> [settle steps]
With settle steps s, the cost is that of the steps after the first s (the fluidized case:
its start settles first), from the progress lines' cumulative cost; the breakdown is over
all steps. Without a DEM-alone run (-), its columns are empty."""

import pathlib
import re
import sys


def timer_sections(text: str, header: str) -> dict[str, float]:
    """Wall times of a deal.II TimerOutput table printed after the line `header`."""
    block = text.split(header, 1)[1]
    out = {}
    for line in block.splitlines()[1:]:
        m = re.match(r"\|\s*(.+?)\s*\|\s*(\d+)\s*\|\s*([0-9.e+-]+)s\s*\|", line)
        if m:
            out[m.group(1)] = float(m.group(3))
        elif out and not line.startswith(("|", "+")):
            break
    return out


def peak_memory_mb(folder: pathlib.Path) -> list[float]:
    files = sorted(folder.glob("mem.*"), key=lambda p: int(p.suffix[1:]))
    return [int(p.read_text().split()[-1]) / 1024 for p in files]


def main() -> None:
    coupled, ranks, steps = pathlib.Path(sys.argv[1]), int(sys.argv[3]), int(sys.argv[4])
    dem = None if sys.argv[2] == "-" else pathlib.Path(sys.argv[2])
    settle = int(sys.argv[5]) if len(sys.argv) > 5 else 0
    log = (coupled / "log").read_text()
    progress = re.findall(r"^t = (\S+) s .*?Newton \d+\s+([0-9.e+]+) core-s per simulated s",
                          log, re.M)
    if len(progress) != steps:
        sys.exit(f"parse.py: {len(progress)} progress lines in {coupled}/log, expected {steps}")
    cost = float(progress[-1][1])
    if settle > 0:
        # cost(t) = ranks x wall(t) / (t - t0): the window's cost from the two walls.
        t0 = float(progress[0][0]) - (float(progress[1][0]) - float(progress[0][0]))
        t_a, c_a = float(progress[settle - 1][0]), float(progress[settle - 1][1])
        t_b = float(progress[-1][0])
        cost = (cost * (t_b - t0) - c_a * (t_a - t0)) / (t_b - t_a)
    per = dict((k, float(v)) for k, v in re.findall(
        r"(DEM|locate|void fraction|exchange|fluid|forces|output) ([0-9.e+-]+)",
        log.split("Time per fluid step", 1)[1].splitlines()[0]))
    solver = re.search(r"Fluid solver per step: ([0-9.]+) Newton, ([0-9.]+) GMRES", log)
    dem_sections = timer_sections(log, "DEM sections:")
    fluid_sections = timer_sections(log, "Fluid sections:")
    contacts = (dem_sections.get("contact forces", 0.0) +
                dem_sections.get("contact search and ghosts", 0.0)) / steps
    assembly = (fluid_sections.get("assemble jacobian", 0.0) +
                fluid_sections.get("assemble residual", 0.0)) / steps
    setup = fluid_sections.get("preconditioner setup", 0.0) / steps
    gmres = fluid_sections.get("linear solve", 0.0) / steps - setup
    coupling = per["locate"] + per["void fraction"] + per["exchange"] + per["forces"]

    dem_cost = None
    if dem is not None:
        dem_log = (dem / "log").read_text()
        loop = re.search(r"Time loop: ([0-9.e+-]+) s for (\d+) steps", dem_log)
        dem_cost = ranks * float(loop.group(1)) / (int(loop.group(2)) * 1e-5)
    mem = peak_memory_mb(coupled)
    window = f" over steps {settle + 1}-{steps}" if settle else ""

    print(f"ranks={ranks}: coupled {cost:.0f} core-s per simulated s{window} "
          f"(Lethe / this = {70560 / cost:.1f})" +
          (f"; DEM alone {dem_cost:.0f} (coupled / DEM alone = {cost / dem_cost:.2f})"
           if dem_cost else ""))
    print(f"  per fluid step (rank 0, s{', all steps' if settle else ''}): DEM {per['DEM']:.3f} (contact forces + search "
          f"{contacts:.3f}, rest {per['DEM'] - contacts:.3f}); locate + exchange "
          f"{per['locate'] + per['exchange']:.4f}; void fraction {per['void fraction']:.4f}; "
          f"fluid {per['fluid']:.3f} (assembly {assembly:.3f}, preconditioner set-up "
          f"{setup:.3f}, GMRES {gmres:.3f}); forces {per['forces']:.4f}; output {per['output']:.4f}")
    print(f"  Newton {solver.group(1)} and GMRES {solver.group(2)} per step; peak memory per "
          f"rank (MB): {', '.join(f'{m:.0f}' for m in mem)}")
    dem_columns = f"{dem_cost:.0f} | {cost / dem_cost:.2f}" if dem_cost else "- | -"
    print(f"row | {ranks} | {cost:.0f} | {70560 / cost:.1f} | {dem_columns} | "
          f"{per['DEM']:.3f} ({contacts:.3f}) | {per['fluid']:.3f} "
          f"({assembly:.3f} / {setup:.3f} / {gmres:.3f}) | {coupling:.3f} | {per['output']:.3f} | "
          f"{float(solver.group(1)):.2f} / {float(solver.group(2)):.1f} | "
          f"{' / '.join(f'{m:.0f}' for m in mem)} |")
    print(f"summary ranks={ranks} core_seconds_per_simulated_second={cost:.0f}")


if __name__ == "__main__":
    main()
