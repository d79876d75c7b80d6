"""Readers: serial .vtu and parallel .pvtu frames give the same particles; files
not in the format give messages that name the file and what is expected."""

import numpy as np
import pytest

from eunoe_post.io import FormatError, read_axial_pressure_table, read_particle_file, read_pvd
from synthetic import particle_grid, write_axial_table, write_particle_series


def test_serial_and_parallel_frames_agree(tmp_path):
    rng = np.random.default_rng(0)
    n = 1000
    ids = rng.permutation(n) + 100
    pos = rng.uniform(-1, 1, (n, 3))
    dia = rng.uniform(0.001, 0.002, n)
    s = read_pvd(write_particle_series(tmp_path / "s", "a", [0.5], [(ids, pos, dia)]))
    p = read_pvd(write_particle_series(tmp_path / "p", "a", [0.5], [(ids, pos, dia)], ranks=4))
    fs, fp = read_particle_file(s.files[0]), read_particle_file(p.files[0])
    assert s.files[0][0].name == "a_particles.00000.vtu" and p.files[0][0].suffix == ".pvtu"
    np.testing.assert_array_equal(fs.ids, np.sort(ids))
    np.testing.assert_array_equal(fs.ids, fp.ids)
    np.testing.assert_array_equal(fs.positions, fp.positions)
    order = np.argsort(ids)
    np.testing.assert_array_equal(fs.positions, pos[order])
    np.testing.assert_array_equal(fs.diameters, dia[order])


def test_pvd_sorted_by_time(tmp_path):
    (tmp_path / "c.pvd").write_text(
        '<?xml version="1.0"?><VTKFile type="Collection"><Collection>'
        '<DataSet timestep="2" file="b.vtu"/><DataSet timestep="0.5" file="a.vtu"/>'
        "</Collection></VTKFile>")
    c = read_pvd(tmp_path / "c.pvd")
    np.testing.assert_array_equal(c.times, [0.5, 2.0])
    assert c.files[0][0].name == "a.vtu"


def test_missing_array_is_named(tmp_path):
    g = particle_grid([1, 2], [[0, 0, 0], [1, 0, 0]], [0.1, 0.1])
    del g.point_data["diameter"]
    g.save(str(tmp_path / "f.vtu"))
    with pytest.raises(FormatError, match=r"f\.vtu: point data array 'diameter' missing"):
        read_particle_file(tmp_path / "f.vtu")


def test_bad_pvd_and_table_messages(tmp_path):
    with pytest.raises(FormatError, match="no such file"):
        read_pvd(tmp_path / "none.pvd")
    (tmp_path / "bad.pvd").write_text("<VTKFile><Collection><DataSet file='a.vtu'/></Collection></VTKFile>")
    with pytest.raises(FormatError, match="bad.pvd: DataSet 0 lacks the attribute 'timestep'"):
        read_pvd(tmp_path / "bad.pvd")
    (tmp_path / "t.dat").write_text("# time axial_position pressure\n0 0.1 5\n0 0.2\n")
    with pytest.raises(FormatError, match=r"t\.dat:3: 2 columns; expected 3"):
        read_axial_pressure_table(tmp_path / "t.dat")


def test_table_groups_times_and_converts_kinematic(tmp_path):
    path = write_axial_table(tmp_path / "x_axial_pressure.dat", [1.0, 0.0], [0.2, 0.1],
                             [[3.0, 4.0], [1.0, 2.0]])
    t = read_axial_pressure_table(path, density=1000.0)
    np.testing.assert_array_equal(t.times, [0.0, 1.0])
    np.testing.assert_array_equal(t.positions, [0.1, 0.2])
    np.testing.assert_array_equal(t.pressure, [[2000.0, 1000.0], [4000.0, 3000.0]])
