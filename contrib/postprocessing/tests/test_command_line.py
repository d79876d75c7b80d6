"""The eunoe-post command: a mixing run end to end, and bad input ending with exit
status 2 and a message naming the option or file."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np

from eunoe_post.cli import main
from synthetic import write_particle_series


def run(*args):
    """The installed eunoe-post script when there is one, else python -m eunoe_post."""
    script = Path(sys.executable).parent / "eunoe-post"
    cmd = [str(script)] if script.is_file() else [sys.executable, "-m", "eunoe_post"]
    return subprocess.run(cmd + list(args), capture_output=True, text=True, timeout=120)


def run_in_process(capsys, *args):
    """main() in this process (fast): (exit status, stderr)."""
    try:
        status = main(list(args))
    except SystemExit as stop:  # argparse's own errors
        status = stop.code
    return status, capsys.readouterr().err


def test_mixing_command_writes_csv_plot_and_times(tmp_path):
    """A bed where a fraction f(t) = (t - 5)/8 of the particles has swapped places at
    random. Away from the split plane a kept particle sees f/2 of its neighbours in the
    other half and a moved one 1/2 on average, so NNM = 2f - f^2; the correlations fall
    as 1 - f, so Doucet = 1 - (1 - f)^2 = 2f - f^2 too: 90 % at f = 1 - sqrt(0.1)."""
    rng = np.random.default_rng(1)
    n = 4000
    pos0 = np.column_stack([rng.uniform(0, 0.4, n), rng.uniform(-0.05, 0.05, (2, n)).T])
    times = np.linspace(5.0, 15.0, 11)
    frames = []
    for t in times:
        f = min(1.0, (t - 5.0) / 8.0)
        moved = rng.uniform(size=n) < f
        p = pos0.copy()
        p[moved] = pos0[rng.permutation(np.nonzero(moved)[0])]
        frames.append((np.arange(n), p, np.full(n, 0.003)))
    pvd = write_particle_series(tmp_path, "bed", times, frames)
    out = tmp_path / "mix"
    r = run("mixing", "--particles", str(pvd), "--reference-time", "5", "--inlet-velocity", "0.11",
            "--column-height", "1.1", "-o", str(out))
    assert r.returncode == 0, r.stderr
    header = (out / "mixing.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["time", "n_flows", "n_particles"] and "doucet" in header and "nnm_theta" in header
    data = np.genfromtxt(out / "mixing.csv", delimiter=",", names=True)
    np.testing.assert_allclose(data["n_flows"], (times - 5.0) * 0.11 / 1.1)
    assert data["nnm_z"][-1] > 0.9 and data["doucet"][-1] > 0.9
    summary = json.loads((out / "mixing_summary.json").read_text())
    expected = 8.0 * (1.0 - np.sqrt(0.1)) * 0.11 / 1.1  # N_flows^90 = 0.547
    for index in ("nnm_r", "nnm_theta", "nnm_z", "doucet"):
        assert abs(summary["n_flows_to_mix"][index]["90%"] - expected) < 0.05, index
    assert (out / "mixing.png").stat().st_size > 10000
    assert "principal (slowest) component" in r.stdout


def test_bad_input_names_option_or_file(tmp_path, capsys):
    status, err = run_in_process(capsys, "mixing", "--particles", str(tmp_path / "nope.pvd"),
                                 "--reference-time", "0", "--inlet-velocity", "0.1", "--column-height", "1")
    assert status == 2 and "nope.pvd: no such file" in err
    status, err = run_in_process(capsys, "bed", "--particle-density", "-3", "--axial-table", "x.dat")
    assert status == 2 and "--particle-density must be a finite number > 0" in err
    status, err = run_in_process(capsys, "bed", "--particle-density", "2500", "--axial-table",
                                 str(tmp_path / "x.dat"), "--fluid-density", "1000")
    assert status == 2 and "--area (m^2) or --column-diameter" in err
    status, err = run_in_process(capsys, "bed", "--particle-density", "2500", "--area", "0.01",
                                 "--fluid-density", "1000", "--axial-table", str(tmp_path / "x.dat"))
    assert status == 2 and "x.dat: no such file" in err
    status, err = run_in_process(capsys, "mixing", "--particles", "a.pvd", "--reference-time", "0",
                                 "--inlet-velocity", "0.1", "--column-height", "1",
                                 "--doucet-coordinates", "spherical")
    assert status == 2 and "invalid choice: 'spherical'" in err


def test_bad_component_named(tmp_path, capsys):
    n = 50
    pos = np.random.default_rng(0).uniform(size=(n, 3))
    pvd = write_particle_series(tmp_path, "b", [0.0, 1.0], [(np.arange(n), pos, np.full(n, 0.01))] * 2)
    status, err = run_in_process(capsys, "mixing", "--particles", str(pvd), "--reference-time", "0",
                                 "--inlet-velocity", "0.1", "--column-height", "1", "-q",
                                 "--doucet-components", "r,phi", "-o", str(tmp_path / "o"))
    assert status == 2 and "component 'phi' is not one of r, theta, z" in err
