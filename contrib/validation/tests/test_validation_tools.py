"""Tests of the validation campaign's tools (contrib/validation, issue 12)."""

import csv
import math
import re
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import cKDTree

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
import campaign  # noqa: E402
from analyse_run import cost  # noqa: E402
from spread_bed import spread_bed  # noqa: E402

ROOT = HERE.parent.parent.parent


@pytest.mark.parametrize("particle,eps", [(campaign.ALUMINA, 0.5235),
                                          (campaign.ALUMINA, 0.6872),
                                          (campaign.ALGINATE, 0.5076)])
def test_spread_bed_is_a_bed_of_that_voidage_without_overlap(particle, eps):
    d = particle.diameter
    x, h = spread_bed(particle.number, d, eps, campaign.RADIUS, campaign.DISTRIBUTOR_X,
                      campaign.N_SIDES, seed=3)
    assert x.shape == (particle.number, 3)
    # No two spheres overlap (to round-off).
    dist, _ = cKDTree(x).query(x, k=2)
    assert dist[:, 1].min() >= d * (1 - 1e-9)
    # Every sphere lies inside the polygonal section's inscribed circle and between the
    # distributor and the top of the bed; over the mesh's section the bed's solid
    # fraction is 1 - eps.
    r_in = campaign.RADIUS * math.cos(math.pi / campaign.N_SIDES)
    assert np.hypot(x[:, 1], x[:, 2]).max() + d / 2 <= r_in
    assert x[:, 0].min() - d / 2 >= campaign.DISTRIBUTOR_X - 1e-12
    assert x[:, 0].max() + d / 2 <= campaign.DISTRIBUTOR_X + h + 1e-12
    solid = particle.volume / (campaign.AREA_MESH * h)
    assert solid == pytest.approx(1 - eps, rel=1e-12)
    # Spread over the whole height: each fifth of it holds a fifth of the particles
    # (within 8 %: the lattice's layers are discrete).
    counts, _ = np.histogram(x[:, 0], bins=5, range=(campaign.DISTRIBUTOR_X,
                                                      campaign.DISTRIBUTOR_X + h))
    assert np.all(np.abs(counts / (particle.number / 5) - 1) < 0.08)


def test_spread_bed_refuses_a_bed_denser_than_its_lattices():
    with pytest.raises(ValueError, match="do not fit"):
        spread_bed(50000, 0.003, 0.3, 0.05, 0.0)  # solid 0.7 > pi sqrt(3) / 8 = 0.68


def test_cost_weights_each_invocation_by_its_simulated_time(tmp_path):
    log = tmp_path / "log.txt"
    lines = ["# eunoe-fluid-particles a.prm (restart: False)"]
    lines += [f"t = {0.001 * k:g} s  step {k}  particles 10  Newton 2  {c} core-s per "
              f"simulated s  ETA 1 s" for k, c in ((1, 900), (2, 1000))]
    lines += ["# eunoe-fluid-particles a.continue.prm (restart: True)"]
    lines += [f"t = {0.002 + 0.001 * k:g} s  step {k}  particles 10  Newton 2  {c} core-s "
              f"per simulated s  ETA 1 s" for k, c in ((1, 3000), (2, 2500), (3, 2000),
                                                       (4, 2000))]
    log.write_text("\n".join(lines) + "\n")
    c, simulated = cost(log)
    # 2 ms at 1000, then 4 ms at 2000 (each invocation's last line is its average).
    assert simulated == pytest.approx(0.006)
    assert c == pytest.approx((0.002 * 1000 + 0.004 * 2000) / 0.006)


def test_run_files_agree_with_the_campaign_and_its_predictions():
    with open(ROOT / "doc/validation/predictions.csv") as f:
        pred = list(csv.DictReader(f))
    for run in campaign.RUNS:
        text = (ROOT / "examples" / run.folder / f"{run.name}.prm").read_text()

        def value(key):
            m = re.search(r"^\s*set " + re.escape(key) + r"\s*=\s*(\S+)", text, re.M)
            assert m, (run.name, key)
            return m.group(1)

        assert value("drag model") == run.drag
        assert value("saffman lift force") == ("true" if run.lift else "false")
        inlet = re.search(r"subsection u\s+set Function expression\s*=\s*(\S+)", text)
        assert float(inlet.group(1)) == pytest.approx(run.U)
        assert int(value("number of particles")) == run.particle.number
        assert float(value("diameter")) == run.particle.diameter
        row = next(r for r in pred if r["particle"] == run.particle.name
                   and abs(float(r["U_m_s"]) - run.U) < 1e-9)
        if run.start == "packed":
            # The packed start reads the packing's DEM checkpoint and inserts nothing.
            assert value("read dem") == "true"
            assert value("dem file name") == run.packing
            assert "subsection insertion info" not in text
            assert (ROOT / "examples" / run.folder / f"{run.packing}.prm").exists()
        else:
            m = re.search(r"drag-balance height \(voidage\s+([0-9.]+)\)",
                          text.replace("\n#", ""))
            assert m, run.name
            assert float(m.group(1)) == pytest.approx(float(row[f"eps_{run.drag}"]),
                                                      abs=1e-4)
            assert value("read dem") == "false"
        # The buoyant weight per unit area of the run (Eq. 6.35) agrees with the
        # bed-expansion tool's for the circle.
        assert run.particle.buoyant_weight_per_area(campaign.AREA_CIRCLE) == pytest.approx(
            float(row["dp_Pa"]), rel=2e-3)


def _settings(path):
    """The `set key = value` lines of a parameter file, by subsection path."""
    out, stack = {}, []
    for line in path.read_text().splitlines():
        line = line.split("#")[0].strip()
        if line.startswith("subsection "):
            stack.append(line[len("subsection "):].strip())
        elif line == "end":
            stack.pop()
        elif line.startswith("set "):
            k, v = line[4:].split("=", 1)
            out["/".join(stack + [k.strip()])] = v.strip()
    return out


def test_packings_are_appendix_b1_with_the_particle_changed():
    b1 = _settings(ROOT / "examples/thesis-appendix-b/b1-dem-packing-alumina-current-syntax.prm")
    changed = {"simulation control/output path", "restart/filename"}
    particle_keys = {
        "lagrangian physical properties/particle type 0/diameter": "diameter",
        "lagrangian physical properties/particle type 0/number of particles": "number",
        "lagrangian physical properties/particle type 0/density particles": "density",
    }
    batch = "insertion info/inserted number of particles at each time step"
    for name, particle in campaign.PARTICLES.items():
        mine = _settings(ROOT / f"examples/lsfb-{name}/packing-{name}.prm")
        assert set(mine) == set(b1)
        assert mine["restart/filename"] == f"packing-{name}"
        for k, v in b1.items():
            if k in particle_keys:
                assert float(mine[k]) == getattr(particle, particle_keys[k])
            elif k == batch:
                assert int(mine[k]) == campaign.PACKING_BATCH[name]
            elif k not in changed:
                assert mine[k] == v, (name, k)
    # B.1 itself for the alumina: the campaign's alumina is B.1's, batch included.
    assert float(b1["lagrangian physical properties/particle type 0/diameter"]) == \
        campaign.ALUMINA.diameter
    assert int(b1[batch]) == campaign.PACKING_BATCH["alumina"]


def test_run_case_sets_keys_and_keeps_runs_outside_the_work_tree(tmp_path):
    import run_case
    text = "subsection restart\n  set restart    = false\nend\n  set time end = 20.0\n"
    new = run_case.set_key(run_case.set_key(text, "restart", "true", "f"), "time end",
                           "1.5", "f")
    assert "set restart    = true" in new and "set time end = 1.5" in new
    with pytest.raises(SystemExit):
        run_case.set_key(text, "no such key", "1", "f")
    with pytest.raises(SystemExit, match="outside the work tree"):
        run_case.main(["alumina-U0.1570", "--run-dir", str(ROOT / "build" / "x")])


def test_run_lane_reads_the_simulated_time_and_skips_finished_runs(tmp_path, monkeypatch):
    import run_lane
    monkeypatch.setattr(run_lane, "RUNS_HOME", tmp_path)
    assert run_lane.simulated("alumina-U0.1570") == 0.0
    out = tmp_path / "alumina-U0.1570" / "output-alumina-U0.1570"
    out.mkdir(parents=True)
    (out / "alumina-U0.1570_time_series.csv").write_text(
        "time,pressure_drop_Pa\n0.001,3600\n0.002,3650\n")
    assert run_lane.simulated("alumina-U0.1570") == pytest.approx(0.002)
    (tmp_path / "alumina-U0.1570" / "finished").write_text("averaged at 7 s\n")
    calls = []
    monkeypatch.setattr(run_lane.subprocess, "run", lambda *x, **k: calls.append(x))
    assert run_lane.main(["alumina-U0.1570"]) == 0
    assert calls == []  # a finished run is not started again
    assert "skipped" in (tmp_path / "lane-alumina-U0.1570.log").read_text()


def finished_markers(run_lane):
    return run_lane.RUNS_HOME.glob("*/finished")


def record_lane_calls(run_lane, monkeypatch):
    """The lane's subprocesses, recorded (script name and arguments) instead of run; each
    answers as analyse_run.py does for a run the protocol has averaged."""
    calls = []

    class Done:
        returncode = 0
        stdout = '{"row": {"state": "averaged"}}'

    def fake_run(args, **kwargs):
        calls.append([Path(x).name for x in args[1:2]] + list(args[2:]))
        # No run is marked finished before its frames are analysed: a lane waiting
        # `--after` it would start beside the analyses.
        assert not any(finished_markers(run_lane)), "finished before the frames' analyses"
        return Done()

    monkeypatch.setattr(run_lane.subprocess, "run", fake_run)
    return calls


def write_checkpoint_index(out, t):
    """A coupled checkpoint's index at time t, as CFDDEMSolver writes it."""
    (out / "restart.cfd-dem.checkpoint").write_text(
        "# eunoe-fluid-particles checkpoint (CFDDEMSolver); do not edit\nformat 1\n"
        f"generation {round(t * 10)}\nranks 2\nstep {round(t * 1000)}\n"
        f"time {t.hex()}\n")


def test_run_lane_starts_each_chunk_at_the_checkpoint_not_at_the_series_end(
        tmp_path, monkeypatch):
    """A chunk cut off by a session's end leaves the series at 2.095 s and the last
    checkpoint at 2.0 s: the next chunk runs from 2.0 s to 3.0 s (on the checkpoints'
    grid), not to 3.095 s, which would make every later chunk compute 0.095 s twice."""
    import run_lane
    monkeypatch.setattr(run_lane, "RUNS_HOME", tmp_path)
    run = "alginate-U0.00424-packed"
    out = tmp_path / run / f"output-{run}"
    out.mkdir(parents=True)
    assert run_lane.checkpoint_time(run) == 0.0
    (out / f"{run}_time_series.csv").write_text("time,pressure_drop_Pa\n2.095,43\n")
    write_checkpoint_index(out, 2.0)
    assert run_lane.checkpoint_time(run) == 2.0
    reached = {run: 2.095}
    answers = ["running", "running", "averaged"]
    calls = simulate_lane(run_lane, monkeypatch, reached, lambda r: answers.pop(0))
    write_checkpoint_index(out, 2.0)  # simulate_lane wrote one at the series' end
    assert run_lane.main(["--chunk", "1", "--ranks", "2", run]) == 0
    ends = [float(c[c.index("--time-end") + 1]) for c in calls if c[0] == "run_case.py"]
    assert ends == [3.0, 4.0]


def simulate_lane(run_lane, monkeypatch, reached, state_of):
    """The lane's subprocesses, recorded (script name and arguments) instead of run:
    each chunk of run_case.py moves its run's time series to its --time-end (``reached``
    holds each run's simulated time), and analyse_run.py without the frames answers
    ``state_of(run)``."""
    calls = []

    def write_series(run):
        out = run_lane.RUNS_HOME / run / f"output-{run}"
        out.mkdir(parents=True, exist_ok=True)
        (out / f"{run}_time_series.csv").write_text(
            f"time,pressure_drop_Pa\n{reached[run]},43\n")
        write_checkpoint_index(out, reached[run])

    class Answer:
        returncode = 0
        stdout = ""

    def fake_run(args, **kwargs):
        call = [Path(x).name for x in args[1:2]] + list(args[2:])
        calls.append(call)
        answer = Answer()
        if call[0] == "run_case.py" and "--time-end" in call:
            reached[call[1]] = float(call[call.index("--time-end") + 1])
            write_series(call[1])
        if call[0] == "analyse_run.py" and "--no-frames" in call:
            answer.stdout = f'{{"row": {{"state": "{state_of(call[1])}"}}}}'
        return answer

    monkeypatch.setattr(run_lane.subprocess, "run", fake_run)
    for run in reached:
        write_series(run)
    return calls


def test_run_lane_analyses_a_continued_run_before_its_next_chunk(tmp_path, monkeypatch):
    """A run with a time series is analysed first; when the protocol says `averaged`,
    the lane marks it finished, analyses its frames and starts no chunk of it (the next
    run follows)."""
    import run_lane
    monkeypatch.setattr(run_lane, "RUNS_HOME", tmp_path)
    out = tmp_path / "alumina-U0.1570" / "output-alumina-U0.1570"
    out.mkdir(parents=True)
    (out / "alumina-U0.1570_time_series.csv").write_text("time,pressure_drop_Pa\n7.0,3650\n")
    calls = record_lane_calls(run_lane, monkeypatch)
    assert run_lane.main(["alumina-U0.1570"]) == 0
    # Then the frames' analyses, at once, before the folder can be lost.
    assert calls == [["analyse_run.py", "alumina-U0.1570", "--no-frames"],
                     ["analyse_run.py", "alumina-U0.1570"],
                     ["slip_deficit.py", "alumina-U0.1570"]]
    assert (tmp_path / "alumina-U0.1570" / "finished").read_text().startswith(
        "averaged at 7.000 s")


def test_run_lane_waits_for_the_other_lanes_packing_and_runs_its_own_on_2_ranks(
        tmp_path, monkeypatch):
    """--after: no run starts before the named folder has `finished` (the packing on
    2 ranks holds both cores); --packing-ranks: the lane's packing gets that many ranks."""
    import run_lane
    monkeypatch.setattr(run_lane, "RUNS_HOME", tmp_path)
    calls, sleeps = [], []

    def fake_sleep(seconds):
        sleeps.append(seconds)
        if len(sleeps) == 3:  # the packing finishes while the lane waits
            (tmp_path / "packing-alumina").mkdir()
            (tmp_path / "packing-alumina" / "finished").write_text("done\n")

    class Ok:
        returncode = 0
        stdout = ""

    def fake_run(args, **kwargs):
        calls.append((len(sleeps), [Path(x).name for x in args[1:2]] + list(args[2:])))
        return Ok()

    monkeypatch.setattr(run_lane.time, "sleep", fake_sleep)
    monkeypatch.setattr(run_lane.subprocess, "run", fake_run)
    (tmp_path / "alumina-U0.1570").mkdir()
    (tmp_path / "alumina-U0.1570" / "finished").write_text("averaged\n")
    assert run_lane.main(["--after", "alumina-U0.1570", "--after", "packing-alumina",
                          "--packing-ranks", "2", "--poll", "5", "packing-alginate"]) == 0
    assert sleeps == [5, 5, 5]
    # Started only after the third poll, on 2 ranks.
    assert calls == [(3, ["run_case.py", "packing-alginate", "--ranks", "2"])]
    log = (tmp_path / "lane-packing-alginate.log").read_text()
    assert "waiting for packing-alumina" in log and "packing-alumina has finished" in log
    assert "alumina-U0.1570 has finished" in log


def test_run_lane_runs_its_coupled_chunks_on_the_ranks_asked(tmp_path, monkeypatch):
    """A new run's first chunk goes from 0 to --chunk on --ranks ranks, then the
    protocol decides."""
    import run_lane
    monkeypatch.setattr(run_lane, "RUNS_HOME", tmp_path)
    calls = record_lane_calls(run_lane, monkeypatch)
    (tmp_path / "alginate-U0.0106").mkdir()  # run_case.py would make it
    assert run_lane.main(["--chunk", "1.5", "--ranks", "2", "alginate-U0.0106"]) == 0
    assert calls[:2] == [["run_case.py", "alginate-U0.0106", "--time-end", "1.5", "--ranks",
                          "2"], ["analyse_run.py", "alginate-U0.0106", "--no-frames"]]


def test_run_lane_goes_past_the_files_time_end_only_when_asked(tmp_path, monkeypatch):
    """An alginate run still `running` at its file's 35 s is done there (its frames
    analysed, `finished` written); with --time-end 36 it gets a chunk to 36 s first, and
    is done there."""
    import run_lane
    monkeypatch.setattr(run_lane, "RUNS_HOME", tmp_path)
    for argv, chunks, end in ((["alginate-U0.0106"], [], "35.000"),
                              (["--time-end", "36", "alginate-U0.0106"], ["36.0"], "36.000")):
        (tmp_path / "alginate-U0.0106" / "finished").unlink(missing_ok=True)
        calls = simulate_lane(run_lane, monkeypatch, {"alginate-U0.0106": 35.0},
                              lambda run: "running")
        assert run_lane.main(["--chunk", "1"] + argv) == 0
        assert [c[c.index("--time-end") + 1] for c in calls if c[0] == "run_case.py"] == chunks
        assert calls[-2:] == [["analyse_run.py", "alginate-U0.0106"],
                              ["slip_deficit.py", "alginate-U0.0106"]]
        assert (tmp_path / "alginate-U0.0106" / "finished").read_text() == \
            f"running at {end} s\n"
    with pytest.raises(SystemExit):
        run_lane.main(["--time-end", "0", "alginate-U0.0106"])


def test_cpu_cost_is_the_runs_cpu_time_over_its_simulated_time(tmp_path):
    """run_case.py records each invocation's CPU time against the simulated time of its
    progress lines (a continued run starts one fluid step after its checkpoint);
    analyse_run.py divides the sums. A paused invocation's wall-clock rate (the progress
    line's 5000) does not enter it."""
    import analyse_run
    import run_case
    run_case.record_cpu(tmp_path, 1200.0, "t = 6.601 s  step 6601  particles 1  Newton 2  "
                        "900 core-s per simulated s  ETA 1 s\n"
                        "t = 7.600 s  step 7600  particles 1  Newton 2  "
                        "5000 core-s per simulated s  ETA 0 s\n")
    run_case.record_cpu(tmp_path, 50.0, "no progress line: nothing recorded\n")
    run_case.record_cpu(tmp_path, 600.0, "t = 0.001 s  step 1  particles 1  Newton 3  "
                        "1 core-s per simulated s  ETA 1 s\n"
                        "t = 0.500 s  step 500  particles 1  Newton 2  "
                        "1 core-s per simulated s  ETA 1 s\n")
    rows = (tmp_path / "cpu.txt").read_text().split("\n")
    assert rows[:2] == ["1200.000 1.000000", "600.000 0.500000"]
    c, simulated = analyse_run.cpu_cost(tmp_path / "cpu.txt")
    assert simulated == pytest.approx(1.5)
    assert c == pytest.approx(1800.0 / 1.5)
    assert math.isnan(analyse_run.cpu_cost(tmp_path / "none.txt")[0])


def test_start_check_compares_each_packed_run_with_its_spread_twin():
    """The verdict waits for both runs to be averaged, then holds the difference of
    their voidages against 0.01; the standard error adds the two in quadrature."""
    rows = [{"run": "alumina-U0.1570", "eps": 0.651, "eps_sem": 0.003, "state": "averaged"},
            {"run": "alumina-U0.1570-packed", "eps": 0.659, "eps_sem": 0.004,
             "state": "running"},
            {"run": "alginate-U0.0106-packed", "eps": 0.70, "eps_sem": 0.01,
             "state": "averaged"}]
    (c,) = campaign.start_check(rows)  # the alginate has no spread twin yet
    assert (c["packed"], c["spread"], c["verdict"]) == ("alumina-U0.1570-packed",
                                                         "alumina-U0.1570", "pending")
    assert c["difference"] == pytest.approx(0.008)
    assert c["difference_sem"] == pytest.approx(0.005)
    rows[1]["state"] = "averaged"
    assert campaign.start_check(rows)[0]["verdict"] == "pass"
    rows[1]["eps"] = 0.6395
    assert campaign.start_check(rows)[0]["verdict"] == "fail"


@pytest.mark.parametrize("law", ["rong", "difelice", "beetstra", "gidaspow",
                                 "gidaspow_lethe"])
def test_slip_deficit_drag_balance_agrees_with_eunoe_bed_expansion(law):
    """slip_deficit.py's drag balance (Python) against eunoe-bed-expansion's (C++), the
    committed predictions.csv, at every velocity of the campaign; and the per-particle
    drag of a particle at rest in a uniform bed at slip U / eps is the balance's drag."""
    import slip_deficit as sd
    with open(ROOT / "doc/validation/predictions.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) >= 5
    for r in rows:
        p, U = campaign.PARTICLES[r["particle"]], float(r["U_m_s"])
        assert sd.drag_balance(law, U, p) == pytest.approx(float(r[f"eps_{law}"]), abs=2e-5)
        eps = float(r[f"eps_{law}"])
        rel = np.array([[U / eps, 0.0, 0.0]])
        d = np.array([p.diameter])
        assert sd.drag_x(law, np.array([eps]), rel, d)[0] == pytest.approx(
            sd.balance_drag(law, eps, U, p.diameter), rel=1e-12)


def _bed_frame(eps_of_y, flux_of_y, points, v_x=0.0, law="rong"):
    """A box bed, 0 < x < 0.2 m, |y|, |z| < 0.04 m: the fluid with void fraction and
    superficial flux given as functions of y, and particles at @p points moving axially
    at v_x, each with the drag of @p law at its state and no pressure force."""
    import pyvista as pv
    import slip_deficit as sd
    grid = pv.ImageData(dimensions=(21, 9, 9), spacing=(0.01, 0.01, 0.01),
                        origin=(0.0, -0.04, -0.04)).cast_to_unstructured_grid()
    y = np.asarray(grid.points)[:, 1]
    eps = eps_of_y(y)
    vel = np.zeros((grid.n_points, 3))
    vel[:, 0] = flux_of_y(y) / eps
    grid.point_data["void_fraction"] = eps
    grid.point_data["velocity"] = vel
    n = len(points)
    d = np.full(n, campaign.ALUMINA.diameter)
    parts = pv.PolyData(points)
    pv_vel = np.zeros((n, 3))
    pv_vel[:, 0] = v_x
    parts.point_data["velocity"] = pv_vel
    parts.point_data["diameter"] = d
    e_p, u_p = eps_of_y(points[:, 1]), flux_of_y(points[:, 1]) / eps_of_y(points[:, 1])
    rel = np.zeros((n, 3))
    rel[:, 0] = u_p - v_x
    force = np.zeros((n, 3))
    force[:, 0] = sd.drag_x(law, e_p, rel, d)
    parts.point_data["drag_force"] = force
    parts.point_data["pressure_force"] = np.zeros((n, 3))
    return grid, parts


def test_slip_deficit_of_a_uniform_bed_is_none():
    """Uniform void fraction and flux, particles at rest: they see the superficial
    velocity, the sampled drag is the frame's, and the balance at U_eff is that at U."""
    import slip_deficit as sd
    rng = np.random.default_rng(5)
    pts = np.column_stack([rng.uniform(0.01, 0.19, 500), rng.uniform(-0.035, 0.035, 500),
                           rng.uniform(-0.035, 0.035, 500)])
    U = 0.122
    grid, parts = _bed_frame(lambda y: np.full_like(y, 0.6), lambda y: np.full_like(y, U),
                             pts)
    r = sd.frame_slip(grid, parts, "rong", campaign.ALUMINA, 0.0, 0.2, radius=0.04)
    assert r["U_eff"] == pytest.approx(U, rel=1e-9)
    assert r["flux_volume"] == pytest.approx(U, rel=1e-9)
    assert r["eps_p"] == pytest.approx(0.6)
    assert r["drag_check"] == pytest.approx(1.0, rel=1e-9)
    for name, _, _ in sd.BLOCKS:
        assert r[f"block_{name}"] == pytest.approx(U, rel=1e-9)
    w = (campaign.ALUMINA.density - campaign.RHO_F) * math.pi * \
        campaign.ALUMINA.diameter**3 / 6 * campaign.G
    assert r["drag_share"] == pytest.approx(
        sd.balance_drag("rong", 0.6, U, campaign.ALUMINA.diameter) / w, rel=1e-9)


def test_slip_deficit_when_the_flow_passes_the_loose_half():
    """Two halves across y: dense (eps 0.5) with flux 0.08 m/s, loose (eps 0.7) with 0.16;
    the volume mean flux is 0.12. Particles fill each half in proportion to its solid
    fraction (0.5 : 0.3), so their mean flux is (0.5 x 0.08 + 0.3 x 0.16) / 0.8 = 0.11;
    rising at 0.01 m/s takes eps v off the slip as well."""
    import slip_deficit as sd
    rng = np.random.default_rng(7)
    n_dense, n_loose = 5000, 3000
    y = np.concatenate([rng.uniform(-0.035, -0.015, n_dense),
                        rng.uniform(0.015, 0.035, n_loose)])
    pts = np.column_stack([rng.uniform(0.01, 0.19, y.size), y,
                           rng.uniform(-0.035, 0.035, y.size)])

    def eps_of(yy):
        return np.where(yy < 0, 0.5, 0.7)

    def flux_of(yy):
        return np.where(yy < 0, 0.08, 0.16)

    # Nodes at y = 0 take the loose side's values, so the row of cells below y = 0 has
    # the flux 0.12 (its vertices' mean): the dense side's cells average 0.09, the loose
    # side's 0.16, the bed's 0.125. With one ring (radius 1 m) the quadrant blocks split
    # the halves: the particles' mean of their block's flux is (5 x 0.09 + 3 x 0.16) / 8.
    grid, parts = _bed_frame(eps_of, flux_of, pts, v_x=0.01)
    r = sd.frame_slip(grid, parts, "rong", campaign.ALUMINA, 0.0, 0.2, radius=1.0)
    assert r["flux_volume"] == pytest.approx(0.125, rel=1e-9)
    assert r["block_ring"] == pytest.approx(0.125, rel=1e-9)
    assert r["block_quadrant_4_cells"] == pytest.approx((5 * 0.09 + 3 * 0.16) / 8,
                                                        rel=1e-9)
    assert r["flux_p"] == pytest.approx((0.5 * 0.08 + 0.3 * 0.16) / 0.8, rel=1e-9)
    assert r["solids_p"] == pytest.approx(0.01 * (0.5 * 0.5 + 0.3 * 0.7) / 0.8, rel=1e-9)
    assert r["U_eff"] == pytest.approx(r["flux_p"] - r["solids_p"])
    assert r["drag_check"] == pytest.approx(1.0, rel=1e-9)
    # Lower slip, lower drag: the balance at U_eff is denser than at the volume flux.
    assert sd.drag_balance("rong", r["U_eff"], campaign.ALUMINA) < sd.drag_balance(
        "rong", 0.12, campaign.ALUMINA) - 0.02


@pytest.mark.parametrize("mode,length", [("pcm", None), ("pcm", 0.0), ("spm", 0.01)])
def test_frozen_bed_file_is_the_runs_with_the_particles_frozen(mode, length):
    """frozen_bed.py changes only what freezes the bed and picks the filter: gravity 0,
    the density times 1e6, outputs every 10 steps, no checkpoint; every other line of the
    run's file stays."""
    import frozen_bed
    run = campaign.RUNS_BY_NAME["alumina-U0.1220"]
    source = ROOT / "examples" / run.folder / f"{run.name}.prm"
    text = source.read_text()
    new = frozen_bed.frozen_prm(text, source, run, mode, length, 1, 0.15)

    def value(t, key):
        m = re.search(r"^\s*set " + re.escape(key) + r"\s*=\s*(.*?)\s*$", t, re.M)
        return m.group(1) if m else None

    assert value(new, "g") == "0, 0, 0"
    assert float(value(new, "density particles")) == pytest.approx(
        frozen_bed.FREEZE * float(value(text, "density particles")))
    assert float(value(new, "time end")) == 0.15
    assert value(new, "output frequency") == "10"
    assert value(new, "checkpoint") == "false"
    assert value(new, "mode") == mode
    assert float(value(new, "l2 smoothing length")) == (
        float(value(text, "l2 smoothing length")) if length is None else length)
    assert (value(new, "particle refinement factor") == "1") == (mode == "spm")
    changed = {"g", "density particles", "time end", "output frequency", "checkpoint",
               "mode", "l2 smoothing length", "particle refinement factor"}
    keep = [l for l in text.splitlines()
            if not any(re.match(r"\s*set " + re.escape(k) + r"\s*=", l) for k in changed)]
    assert [l for l in new.splitlines() if l in keep] == keep


def summary_row(run, eps, db=0.70, rz=0.70, rz1=0.70, state="averaged", sem=0.001):
    """The columns of a summary row that start_check and voidage_rmse read, for @p run
    of campaign.RUNS with voidage @p eps and predictions @p db, @p rz, @p rz1."""
    r = campaign.RUNS_BY_NAME[run]
    return {"run": run, "particle": r.particle.name, "U_m_s": r.U, "drag": r.drag,
            "lift": "on" if r.lift else "off", "state": state, "eps": eps,
            "eps_sem": sem, "eps_drag_balance": db, "eps_rz_k": rz, "eps_rz_k1": rz1}


def test_voidage_rmse_takes_the_averaged_standard_runs_only():
    """Eq. 6.38 per particle over the averaged Rong, lift, spread runs; a running run, a
    no-lift run, another drag law and a packed start are left out."""
    row = summary_row
    rows = [row("alumina-U0.0849", 0.50, 0.52, 0.52, 0.49),
            row("alumina-U0.1220", 0.55, 0.61, 0.60, 0.56),
            row("alumina-U0.1570", 0.64, 0.69, 0.67, 0.63, state="running"),
            row("alumina-U0.1570-nolift", 0.0, 0.69, 0.67, 0.63),
            row("alumina-U0.1220-difelice", 0.0, 0.60, 0.60, 0.56),
            row("alumina-U0.1570-packed", 0.0, 0.69, 0.67, 0.63)]
    r = campaign.voidage_rmse(rows)
    assert list(r) == ["alumina"]
    assert r["alumina"]["runs"] == 2
    assert r["alumina"]["velocities"] == [0.0849, 0.122]
    assert r["alumina"]["drag_balance"] == pytest.approx(math.sqrt((0.02**2 + 0.06**2) / 2))
    assert r["alumina"]["rz_k"] == pytest.approx(math.sqrt((0.02**2 + 0.05**2) / 2))
    assert r["alumina"]["rz_k1"] == pytest.approx(math.sqrt((0.01**2 + 0.01**2) / 2))


def test_a_failed_start_check_moves_that_particle_alone_to_packed_starts():
    """Issue 20: a particle whose start check failed takes its RMSE over its packed runs;
    a passed or pending check keeps the spread runs."""
    row = summary_row
    rows = [row("alumina-U0.1570", 0.645), row("alumina-U0.1570-packed", 0.646),
            row("alginate-U0.0106", 0.66), row("alginate-U0.0106-packed", 0.64, state="running"),
            row("alginate-U0.00424-packed", 0.50, state="running")]
    assert campaign.campaign_starts(campaign.start_check(rows)) == {
        "alumina": "spread", "alginate": "spread"}  # alginate's check still pending
    assert campaign.voidage_rmse(rows)["alginate"]["runs"] == 1
    rows[3]["state"] = "averaged"  # -0.02: the alginate check fails
    starts = campaign.campaign_starts(campaign.start_check(rows))
    assert starts == {"alumina": "spread", "alginate": "packed"}
    r = campaign.voidage_rmse(rows)
    assert (r["alumina"]["start"], r["alumina"]["runs"]) == ("spread", 1)
    assert (r["alginate"]["start"], r["alginate"]["velocities"]) == ("packed", [0.0106])
    assert r["alginate"]["drag_balance"] == pytest.approx(0.06)
    rows[4]["state"] = "averaged"
    assert campaign.voidage_rmse(rows)["alginate"]["drag_balance"] == pytest.approx(
        math.sqrt((0.06**2 + 0.20**2) / 2))


def write_synthetic_run(folder, run, t, height, voidage):
    """An output folder analyse_run.py reads: the time series (a fully fluid-carried
    bed at the buoyant weight's pressure drop) and an empty log (no cost)."""
    out = folder / run.name / f"output-{run.name}"
    out.mkdir(parents=True, exist_ok=True)
    pt = run.particle
    w = pt.buoyant_weight_per_area(campaign.AREA_MESH) * campaign.AREA_MESH
    with open(out / f"{run.name}_time_series.csv", "w") as f:
        f.write("time,pressure_drop_Pa,bed_height_m,bed_voidage,buoyant_weight_N,"
                "fluid_carries_N\n")
        for k in range(len(t)):
            f.write(f"{t[k]:.4f},{w / campaign.AREA_MESH:.4f},{height[k]:.7f},"
                    f"{voidage[k]:.6f},{w:.6f},{w:.6f}\n")
    (out / "log.txt").write_text("")


def test_analyse_run_refuses_a_window_whose_voidage_rises_under_a_u_shaped_height(
        tmp_path, monkeypatch):
    """alginate-U0.00424's series in outline: the bed height contracts and re-expands
    (fitted height drift 0 over 2-9 s), while the pressure-slope voidage rises 0.004 per
    s, 0.028 over the window. The height test alone averaged it; the protocol keeps it
    running. The same height with the voidage still (its trend is the noise's, 0.002)
    is averaged. --no-frames keeps the frames' results of the last summary with the
    start they came from; --series-from-doc, on a window that the trend test does not
    move, keeps the last summary's statistics and adds the trend."""
    import json
    import shutil
    import analyse_run
    run = campaign.RUNS_BY_NAME["alginate-U0.00424"]
    pt = run.particle
    root = tmp_path / "root"
    (root / "doc/validation").mkdir(parents=True)
    shutil.copy(analyse_run.ROOT / "doc/validation/predictions.csv",
                root / "doc/validation/predictions.csv")
    monkeypatch.setattr(analyse_run, "ROOT", root)
    t = np.arange(0.001, 9.0 + 1e-9, 1e-3)
    eps_h = 0.48 + 5e-4 * (t - 5.5)**2
    height = pt.volume / (campaign.AREA_MESH * (1 - eps_h))
    rng = np.random.default_rng(11)
    noise = np.convolve(rng.normal(0, 0.002, len(t) + 49), np.ones(50) / np.sqrt(50),
                        mode="valid")
    dest = root / "doc/validation" / run.name

    def analyse(voidage, *options):
        write_synthetic_run(tmp_path / "runs", run, t, height, voidage)
        assert analyse_run.main([run.name, "--run-dir", str(tmp_path / "runs" / run.name),
                                 "--no-frames", *options]) == 0
        return json.loads((dest / "summary_row.json").read_text())

    rising = analyse(0.47 + 4e-3 * t + noise)
    assert rising["row"]["state"] == "running"
    assert rising["extra"]["eps_trend_change"] > 0.02
    from eunoe_post.fluidized_bed import drift_free_start
    height_only = drift_free_start(t, eps_h, 0.5, pt.average_window, 0.005)
    assert height_only < 2.0  # the height test alone passes the window

    still = analyse(0.48 + noise)
    assert still["row"]["state"] == "averaged"
    assert still["extra"]["average_from_s"] == pytest.approx(height_only)

    # A summary with frames' results, as a run analysed with its frames leaves.
    still["extra"]["channelling"] = {"ratio": -32.0}
    still["extra"]["frames_from_s"] = 0.5
    (dest / "summary_row.json").write_text(json.dumps(still))
    again = analyse(0.48 + noise)
    assert again["extra"]["channelling"] == {"ratio": -32.0}
    assert again["extra"]["frames_from_s"] == pytest.approx(0.5)

    # The committed series, every 10th step: the window holds, the statistics stay.
    shutil.copy(tmp_path / "runs" / run.name / f"output-{run.name}" /
                f"{run.name}_time_series.csv", dest / "time_series.csv")
    again["row"]["eps"] = 0.4812345  # marks the full-resolution statistics
    (dest / "summary_row.json").write_text(json.dumps(again))
    shutil.rmtree(tmp_path / "runs")
    assert analyse_run.main([run.name, "--series-from-doc"]) == 0
    kept = json.loads((dest / "summary_row.json").read_text())
    assert kept["row"]["eps"] == 0.4812345
    assert abs(kept["extra"]["eps_trend_change"]) < 0.005
    assert kept["extra"]["channelling"] == {"ratio": -32.0}


def test_run_lane_rotate_packs_first_then_gives_each_run_a_chunk_in_turn(
        tmp_path, monkeypatch):
    """--rotate: the packing runs to its end first; then the coupled runs take one chunk
    each in turn, each continuing from its own simulated time, and a run leaves the
    rotation once the protocol says averaged (its frames analysed and `finished`
    written), while the other goes on."""
    import run_lane
    monkeypatch.setattr(run_lane, "RUNS_HOME", tmp_path)
    runs = ["alginate-U0.0106", "alginate-U0.00424"]
    reached = {"alginate-U0.0106": 11.9, "alginate-U0.00424": 9.0}
    answers = {"alginate-U0.0106": ["running", "running", "averaged"],
               "alginate-U0.00424": ["running", "running", "running", "averaged"]}
    calls = simulate_lane(run_lane, monkeypatch, reached, lambda run: answers[run].pop(0))
    assert run_lane.main(["--rotate", "--chunk", "1", "--ranks", "2", "packing-alginate",
                          *runs]) == 0
    chunks = [(c[1], c[3]) for c in calls if c[0] == "run_case.py" and "--time-end" in c]
    assert calls[0] == ["run_case.py", "packing-alginate", "--ranks", "1"]
    # Each continued run is analysed first (running), then the chunks alternate.
    assert chunks == [("alginate-U0.0106", "12.9"), ("alginate-U0.00424", "10.0"),
                      ("alginate-U0.0106", "13.9"), ("alginate-U0.00424", "11.0"),
                      ("alginate-U0.00424", "12.0")]
    for run in runs:
        assert (tmp_path / run / "finished").read_text().startswith("averaged")
    assert calls.count(["analyse_run.py", "alginate-U0.0106"]) == 1  # the frames, once


def test_axial_voidage_of_a_lattice_is_its_packing_fraction():
    """Particles on a cubic lattice of spacing a fill pi d^3 / (6 a^3) of the space:
    with the lattice's section equal to the area, every slab holding whole lattice
    layers has that voidage's complement; the slab above the top layer is empty."""
    from axial_voidage import slab_voidage
    a, d, layers = 0.005, 0.004, 40  # 0.2 m of lattice: 8 slabs of 0.025 m
    n = 10  # 10 x 10 per layer: the section 0.05 m square
    xs = np.repeat(-0.45 + a * (np.arange(layers) + 0.5), n * n)
    centre, eps = slab_voidage(xs, np.full(len(xs), d), -0.45, 0.025, 10, (n * a)**2)
    assert centre[0] == pytest.approx(0.0125)
    expected = 1 - math.pi * d**3 / (6 * a**3)
    assert eps[:8] == pytest.approx(np.full(8, expected), rel=1e-12)
    assert eps[8:] == pytest.approx([1.0, 1.0])


def test_ring_voidage_gives_each_equal_area_ring_its_own_particles():
    """Three equal-area rings of a square section 0.1 m wide (the outer ring is the
    square less the circle holding 2/3 of it): particles placed at known radii in one
    slab fill each ring's volume, area / 3 x slab, to the share put there, and each
    ring's mean axial velocity is its own particles'. The slab above is empty (nan)."""
    from axial_voidage import ring_slab_voidage
    area, slab, d = 0.01, 0.02, 0.002
    vp = math.pi * d**3 / 6
    ring_volume = area / 3 * slab
    # solid fractions of about 0.3, 0.15 and 0.03 of each ring's volume
    counts = [round(f * ring_volume / vp) for f in [0.3, 0.15, 0.03]]
    r_circle = [math.sqrt(k / 3 * area / math.pi) for k in range(3)]
    radii = [0.5 * (r_circle[0] + r_circle[1]), 0.5 * (r_circle[1] + r_circle[2]),
             0.048]  # the last beyond the 2/3 circle (0.046 m), inside the square
    r = np.concatenate([np.full(n, ri) for n, ri in zip(counts, radii)])
    vx = np.concatenate([np.full(n, u) for n, u in zip(counts, [-0.02, 0.0, 0.03])])
    x = np.full(len(r), -0.45 + 0.5 * slab)
    eps, v = ring_slab_voidage(x, r, np.full(len(r), d), vx, -0.45, slab, 2, area, 3)
    assert eps.shape == (2, 3)
    assert eps[0] == pytest.approx([1 - n * vp / ring_volume for n in counts], rel=1e-12)
    assert eps[0] == pytest.approx([0.7, 0.85, 0.97], abs=2e-3)
    assert v[0] == pytest.approx([-0.02, 0.0, 0.03])
    assert eps[1] == pytest.approx([1.0, 1.0, 1.0]) and np.all(np.isnan(v[1]))


def test_bottom_layer_counts_the_solids_the_field_puts_below_the_distributor():
    """A column of cells 1 cm high and 1 cm2 in section, the distributor at a cell face:
    the field's solids below it are sum (1 - eps) V of the cells below; each layer above
    compares the field's voidage with that of the particles whose centres lie in it."""
    from bottom_layer import layer_voidages
    h, area = 0.01, 1e-4
    xc = -0.45 + h * (np.arange(-3, 5) + 0.5)  # 3 cells below the distributor, 5 above
    eps = np.array([1.0, 0.99, 0.9, 0.7, 0.6, 0.6, 0.6, 0.6])
    vol = np.full(len(xc), area * h)
    vp = np.full(2, 0.2 * area * h)  # two particles of 0.2 cell volume each
    xp = np.array([-0.45 + 0.2 * h, -0.45 + 1.5 * h])  # one in each of the lowest layers
    below, fluid, particles = layer_voidages(xc, eps, vol, xp, vp, -0.45, h, 2)
    assert below == pytest.approx((0.01 + 0.1) * area * h)
    assert fluid == pytest.approx([0.7, 0.6])
    assert particles == pytest.approx([0.8, 0.8])


def test_slab_forces_split_each_slab_between_fluid_acceleration_and_contacts():
    """A bed of equal particles spread evenly over 0.3 m (H = 0.3 m by the mean height),
    each slab of 0.1 H holding a tenth of its weight. The lower half's particles get 1.1
    times their buoyant weight from the fluid and accelerate by the 0.1 (no contacts);
    the upper half's get 0.9 and are held up by contacts (no acceleration). The shares
    are those fractions of the bed's weight, per slab; the 11th slab (above H) is
    empty."""
    from slab_forces import G, slab_shares
    n = 10000
    x = -0.45 + 0.3 * (np.arange(n) + 0.5) / n
    vol = np.full(n, 1e-8)
    w = (3586.0 - 996.78) * G * vol
    lower = x < -0.45 + 0.15
    support = np.where(lower, 1.1, 0.9) * w
    net = np.where(lower, 0.1 * w, 0.0)
    weight, fluid, acc, contacts = slab_shares(x, vol, support, net, 3586.0, 996.78, -0.45)
    assert weight == pytest.approx(np.r_[np.full(10, 0.1), 0.0], abs=1e-12)
    assert fluid == pytest.approx(np.r_[np.full(5, 0.11), np.full(5, 0.09), 0.0], abs=1e-12)
    assert acc == pytest.approx(np.r_[np.full(5, 0.01), np.zeros(6)], abs=1e-12)
    assert contacts == pytest.approx(np.r_[np.zeros(5), np.full(5, 0.01), 0.0], abs=1e-12)


def test_block_means_of_a_line_are_its_values_at_the_block_centres():
    # The mean of a linear function over a block of uniform samples is its value at the
    # block's centre; NaNs (the pressure slope's first steps) are left out, and a block
    # with no finite sample is dropped.
    from start_check_figure import block_means
    t = np.arange(0.0, 3.0, 0.001) + 0.0005
    y = 0.6 + 0.01 * t
    y[t < 0.5] = np.nan
    centres, means = block_means(t, y, 0.5)
    assert np.allclose(centres, [0.75, 1.25, 1.75, 2.25, 2.75])
    assert np.allclose(means, 0.6 + 0.01 * centres, atol=1e-12)


def test_slip_rows_join_the_history_and_the_later_continuation(tmp_path):
    # The figure's slip rows: the history from the start, then only the continuation's
    # rows after the history's end (its first rows repeat the history's last frame), in
    # the history's columns; time must increase for the lines to be drawn right.
    from start_check_figure import slip_rows
    (tmp_path / "slip_history.csv").write_text("time,U_eff,eps_p\n1,0.1,0.5\n2,0.2,0.6\n")
    (tmp_path / "slip_continuation.csv").write_text(
        "time,extra,U_eff,eps_p\n2,9,0.25,0.65\n2.5,9,0.3,0.7\n3,9,0.4,0.8\n")
    rows = slip_rows(tmp_path)
    assert list(rows["time"]) == [1, 2, 2.5, 3]
    assert list(rows["U_eff"]) == [0.1, 0.2, 0.3, 0.4]
    assert rows.dtype.names == ("time", "U_eff", "eps_p")
    (tmp_path / "slip_continuation.csv").unlink()
    assert list(slip_rows(tmp_path)["time"]) == [1, 2]
    (tmp_path / "slip_history.csv").unlink()
    assert slip_rows(tmp_path) is None
