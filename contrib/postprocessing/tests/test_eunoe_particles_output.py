"""Reading real output of eunoe-particles: a small packing produced here.

Under ctest (EUNOE_BINARY_DIR set) a missing executable is a failure; under plain
pytest the test is skipped. EUNOE_PARTICLES overrides the executable's path."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from eunoe_post.fluidized_bed import bed_height, particle_mass, voidage_from_height
from eunoe_post.io import iter_particle_frames, read_pvd

HERE = Path(__file__).parent
N_INSERTED, DIAMETER, DENSITY = 300, 0.003, 2500.0
AREA, LENGTH = 0.02 * 0.02, 0.08


def executable() -> Path | None:
    if os.environ.get("EUNOE_PARTICLES"):
        return Path(os.environ["EUNOE_PARTICLES"])
    if os.environ.get("EUNOE_BINARY_DIR"):
        return Path(os.environ["EUNOE_BINARY_DIR"]) / "bin" / "eunoe-particles"
    return None


def test_small_packing(tmp_path):
    exe = executable()
    if exe is None or not exe.is_file():
        message = f"eunoe-particles not found at {exe} (build the target eunoe-particles)"
        if os.environ.get("EUNOE_BINARY_DIR"):
            pytest.fail(message)
        pytest.skip(message + "; run under ctest or set EUNOE_PARTICLES")
    out = tmp_path / "out"
    prm = tmp_path / "small-packing.prm"
    prm.write_text((HERE / "data" / "small-packing.prm").read_text().replace("@OUTPUT_PATH@", f"{out}/"))
    run = subprocess.run([str(exe), str(prm)], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, f"eunoe-particles failed:\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}"
    coll = read_pvd(out / "packing_particles.pvd")
    assert len(coll) >= 2
    frames = list(iter_particle_frames(coll, show_progress=False))
    last = frames[-1]
    # every inserted particle is there, once, with its diameter
    assert len(last) == N_INSERTED
    assert len(np.unique(last.ids)) == N_INSERTED
    np.testing.assert_allclose(last.diameters, DIAMETER, rtol=1e-12)
    # settled: dropped from up to 7.5 cm (about 1.2 m/s at impact), at rest by the end
    assert last.velocities is not None
    assert np.max(np.linalg.norm(last.velocities, axis=1)) < 0.01
    # all inside the box, resting on the floor at x = 0 (gravity along -x)
    r = DIAMETER / 2
    assert np.all(last.positions[:, 0] >= r * 0.9) and np.all(last.positions[:, 0] <= LENGTH)
    assert np.all(np.abs(last.positions[:, 1:]) <= 0.01 - r * 0.9)
    assert last.positions[:, 0].min() == pytest.approx(r, rel=0.1)
    # the bed height by Eq. 6.36 is consistent with the particle volume: a random
    # packing of spheres in a box 6.7 diameters wide has a porosity between the random
    # close packing (0.36) and loose packings with wall effects (about 0.55)
    mass = particle_mass(last.diameters, DENSITY)
    assert mass == pytest.approx(N_INSERTED * DENSITY * np.pi / 6 * DIAMETER**3, rel=1e-12)
    h = bed_height(last.positions, last.diameters, axis="x", bottom=0.0)
    eps = voidage_from_height(mass, DENSITY, AREA, h)
    print(f"packing: H_b = {h * 1000:.2f} mm, porosity (Eq. 6.36) = {eps:.3f}")
    assert 0.30 < eps < 0.60
    # the highest particle surface is above the mean-based height of a settled bed
    assert bed_height(last.positions, last.diameters, "x", 0.0, "top") >= h
