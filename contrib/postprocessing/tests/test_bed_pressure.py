"""Bed voidage from the pressure slope (Eq. 6.37) and pressure drop (Eq. 6.35) on a
synthetic fluid field with a known linear profile below the bed height."""

import json
import subprocess
import sys

import numpy as np
import pytest

import eunoe_post
from eunoe_post.fluidized_bed import (analyse_bed, fluid_pressure_profiles, pressure_drop_profile,
                                      table_pressure_profiles, voidage_from_slope)
from synthetic import column_mesh, write_axial_table, write_fluid_series, write_particle_series

RHO_P, RHO_F, G = 2500.0, 1000.0, 9.81
LENGTH, SIDE = 1.0, 0.1
AREA = SIDE * SIDE
EPS, HEIGHT = 0.45, 0.4
MASS = RHO_P * AREA * HEIGHT * (1.0 - EPS)  # a bed of voidage EPS and height HEIGHT


def bed_pressure(eps, height, p_out=100.0, tilt=40.0):
    """Dynamic pressure of a fluidized bed along x: slope (1 - eps)(rho_p - rho_f) g up
    to the bed height, constant above, plus a cross-section tilt of zero area mean."""
    grad = (1.0 - eps) * (RHO_P - RHO_F) * G
    return lambda pts: p_out + grad * np.maximum(height - pts[:, 0], 0.0) + tilt * pts[:, 1]


def test_voidage_and_drop_from_fluid_field(tmp_path):
    mesh = column_mesh(LENGTH, SIDE, nx=50, ny=6)
    pvd = write_fluid_series(tmp_path, "cfd", mesh, [0.0], [bed_pressure(EPS, HEIGHT)])
    prof = fluid_pressure_profiles(pvd, axis="x", n_stations=40, show_progress=False)
    res = analyse_bed(RHO_P, RHO_F, AREA, profiles=prof, mass=MASS, gravity=G)
    analytic = MASS * (RHO_P - RHO_F) * G / (RHO_P * AREA)
    assert res.analytic_drop == pytest.approx(analytic, rel=1e-12)
    assert res.voidage_slope[0] == pytest.approx(EPS, rel=1e-3)
    assert res.total_drop[0] == pytest.approx(analytic, rel=1e-3)
    # the fit stops below 90 % of the analytic drop, inside the bed
    fit = res.fits[0]
    assert fit.reached and res.heights[fit.n_points - 1] < 0.9 * HEIGHT + 1e-9


def test_area_weighted_average_on_graded_mesh(tmp_path):
    """On graded cells the plain mean of nodal values is biased by a cross-section
    variation; the area average on the cut is not."""
    mesh = column_mesh(LENGTH, SIDE, nx=10, ny=6)
    quad = lambda pts: 1000.0 * (pts[:, 1] / SIDE) ** 2
    pvd = write_fluid_series(tmp_path, "cfd", mesh, [0.0], [quad])
    prof = fluid_pressure_profiles(pvd, n_stations=5, show_progress=False)
    ny = 6
    # the bilinear interpolant of y^2 on the graded cells: exact mean of its trapezoid rule
    y = np.unique(np.asarray(mesh.points)[:, 1])
    f = 1000.0 * (y / SIDE) ** 2
    trapz = np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(y)) / SIDE
    assert len(y) == ny + 1
    np.testing.assert_allclose(prof.pressure[0], trapz, rtol=1e-9)
    assert abs(np.mean(f) - trapz) > 0.03 * trapz  # the nodal mean is 3.6 % off


def test_axial_table_kinematic_pressure(tmp_path):
    stations = np.linspace(0.0, LENGTH, 51)
    times = [0.0, 0.5, 1.0]
    p_kin = [bed_pressure(EPS, HEIGHT, tilt=0.0)(np.column_stack([stations, 0 * stations, 0 * stations])) / RHO_F
             for _ in times]
    path = write_axial_table(tmp_path / "cfd_axial_pressure.dat", times, stations, p_kin)
    prof = table_pressure_profiles(path, density=RHO_F)
    res = analyse_bed(RHO_P, RHO_F, AREA, profiles=prof, mass=MASS, gravity=G)
    np.testing.assert_allclose(res.voidage_slope, EPS, rtol=1e-3)
    np.testing.assert_allclose(res.total_drop, res.analytic_drop, rtol=1e-3)


def test_fit_ignores_freeboard():
    """Fitting the whole profile (freeboard included) would underestimate the slope;
    cutting at 90 % of the analytic drop recovers it."""
    h = np.linspace(0.0, 1.0, 101)
    grad = (1.0 - EPS) * (RHO_P - RHO_F) * G
    drop = grad * np.minimum(h, HEIGHT)
    fit = voidage_from_slope(h, drop, grad * HEIGHT, RHO_P, RHO_F, G)
    assert fit.voidage == pytest.approx(EPS, rel=1e-9)
    naive = np.polyfit(h, drop, 1)[0]
    assert 1.0 - naive / ((RHO_P - RHO_F) * G) > EPS + 0.1


def test_bed_command_end_to_end(tmp_path):
    """eunoe-post bed on fluid and particle output of a bed that expands to EPS: the
    steady-state averages recover EPS (slope) and the particle voidage (Eq. 6.36)."""
    mesh = column_mesh(LENGTH, SIDE, nx=50, ny=4)
    times = np.arange(0.0, 8.01, 0.25)
    eps_t = EPS - 0.05 * np.exp(-times / 0.5)
    heights = MASS / (RHO_P * AREA * (1.0 - eps_t))
    fluid = write_fluid_series(tmp_path / "out", "cfd", mesh, times,
                               [bed_pressure(e, h) for e, h in zip(eps_t, heights)])
    d = 0.008
    n = int(round(MASS / (RHO_P * np.pi / 6 * d**3)))
    rng = np.random.default_rng(3)
    frames = []
    for h in heights[::4]:
        pos = np.column_stack([rng.uniform(d / 2, h - d / 2, n),
                               rng.uniform(-SIDE / 2 + d / 2, SIDE / 2 - d / 2, (2, n)).T])
        frames.append((np.arange(n), pos, np.full(n, d)))
    parts = write_particle_series(tmp_path / "out", "cfd", times[::4], frames)
    out = tmp_path / "post"
    cmd = [sys.executable, "-m", "eunoe_post", "bed", "--fluid", str(fluid), "--particles", str(parts),
           "--particle-density", str(RHO_P), "--fluid-density", str(RHO_F), "--area", str(AREA),
           "--window", "3", "--stations", "40", "--bed-bottom", "0", "-o", str(out)]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    summary = json.loads((out / "bed_summary.json").read_text())
    stats = summary["statistics"]
    assert summary["steady_state"]["reached"]
    # the transient decays as 0.05 exp(-t/0.5): it is inside a 3-sigma band of a
    # noiseless signal only after the last output before t_end - window; just check it
    # was found after the transient has dropped below 1e-3
    assert summary["steady_state"]["time"] >= 0.5 * np.log(0.05 / 1e-3) - 0.25
    assert stats["voidage_slope"]["mean"] == pytest.approx(EPS, rel=1e-3)
    assert stats["pressure_drop"]["mean"] == pytest.approx(summary["analytic_pressure_drop"], rel=1e-3)
    assert stats["voidage_height"]["mean"] == pytest.approx(EPS, rel=0.02)
    for png in ("bed_pressure_profiles.png", "bed_voidage.png", "bed_pressure_drop.png"):
        assert (out / png).stat().st_size > 10000
    assert "pseudo-steady state" in run.stdout


def test_importable_bed_function_matches(tmp_path):
    stations = np.linspace(0.0, LENGTH, 51)
    p = bed_pressure(EPS, HEIGHT, tilt=0.0)(np.column_stack([stations, 0 * stations, 0 * stations]))
    path = write_axial_table(tmp_path / "t.dat", [0.0], stations, [p])
    res = eunoe_post.bed(axial_table=path, particle_density=RHO_P, fluid_density=RHO_F, area=AREA,
                         particle_mass=MASS, output_dir=tmp_path / "o", plots=False, show_progress=False)
    assert res.voidage_slope[0] == pytest.approx(EPS, rel=1e-3)
    h, dp = pressure_drop_profile(stations, p)
    assert dp[-1] == pytest.approx(res.analytic_drop, rel=1e-9)
