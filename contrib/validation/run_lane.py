#!/usr/bin/env python3
"""One lane of the validation campaign (issue 20): runs the given runs one after the
other, on 1 rank each, and moves on when a run is done.

    run_lane.py [--chunk 2.0] <run> [<run> ...]      (two lanes at a time on 2 cores)

- A packing (packing-<particle>) runs to its file's time end.
- A coupled run goes on in chunks of --chunk simulated seconds, each from the last
  checkpoint to that checkpoint's time plus the chunk (run_case.py --time-end). After
  each chunk analyse_run.py (without the frames) applies the protocol. The run is done
  once its state is `averaged` (pseudo-steady, averaged long enough, drift small) or it
  reaches its file's time end. A done run's frames are then analysed at once
  (analyse_run.py with the frames, slip_deficit.py), before its folder can be lost.
- A run that already has a time series (continued from an earlier lane) is analysed
  before its next chunk, and is done without one if the protocol says so.
- A done run's folder $HOME/eunoe-runs/<run>/ gets `finished` once its frames are
  analysed, and is skipped from then on.
  A packed run therefore goes after its packing in the same lane.

- `--packing-ranks 2` runs the lane's packings on both cores (the B.1 packing of
  72,400 alumina particles: about 50 min on 2 ranks, against 2-3 h on 1 beside another
  lane), so that a packing and its packed run fit one session. The other lane then waits
  with `--after packing-<particle>`: it starts its first run once that folder has
  `finished`, so that no more processes run than there are cores. `--after` may be
  given several times (a 2-rank packing that waits for both lanes' runs).
- `--ranks 2` runs the lane's coupled runs on both cores, one lane alone: an alginate run
  (10-15 simulated s) then spans fewer sessions than on 1 rank beside another lane.
- `--rotate` runs the lane's packings first and then gives each coupled run one chunk in
  turn, until each is done: runs that all need many sessions (the alginate runs, about
  20 simulated s each as in the thesis) then advance together, and each stop finds all
  of them further on.
- `--time-end T` lets the coupled runs go on past their file's time end (Table 6.4's
  20 s alumina, 35 s alginate), to T: issue 20 asks for every run's pseudo-steady
  state however long it takes, and an alginate bed rearranges on the time scale of its
  height over U, 39-64 s (doc/validation.md, "Why the alginate beds still move"). A run
  is then done once it is `averaged` or reaches T.

The lane's log is $HOME/eunoe-runs/lane-<first run>.log.
"""

import argparse
import csv
import datetime
import json
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402
from run_case import PACKINGS, RUNS_HOME, coupled_checkpoint  # noqa: E402


def simulated(run):
    """The last time of the run's time series (0 before its first step)."""
    series = RUNS_HOME / run / f"output-{run}" / f"{run}_time_series.csv"
    if not series.exists():
        return 0.0
    with open(series) as f:
        rows = list(csv.DictReader(f))
    return float(rows[-1]["time"]) if rows else 0.0


def checkpoint_time(run):
    """The time of the run's last coupled checkpoint, where its next chunk starts (0
    without one). Read from the checkpoint's index (`time`, a hexadecimal float, so
    exact): a chunk that a session's end cut off leaves a series past it, and a chunk
    measured from the series' end would stop off the checkpoints' grid, so that every
    later chunk computed again the part after its start's checkpoint (0.095 s of each
    1 s chunk in the sixteenth session)."""
    index = RUNS_HOME / run / coupled_checkpoint(run)
    if not index.exists():
        return 0.0
    for line in index.read_text().splitlines():
        key, _, value = line.partition(" ")
        if key == "time":
            return float.fromhex(value.strip())
    return 0.0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    names = sorted(campaign.RUNS_BY_NAME) + sorted(PACKINGS)
    p.add_argument("runs", nargs="+", choices=names)
    p.add_argument("--chunk", type=float, default=2.0)
    p.add_argument("--ranks", type=int, default=1,
                   help="MPI ranks of the lane's coupled runs (2: one run on both cores)")
    p.add_argument("--packing-ranks", type=int, default=1,
                   help="MPI ranks of the lane's packings (the coupled runs take 1)")
    p.add_argument("--after", action="append", default=[], choices=names,
                   help="wait until this run's folder has `finished` before the first "
                   "run (repeatable: every one of them)")
    p.add_argument("--rotate", action="store_true",
                   help="the packings first, then one chunk of each coupled run in turn")
    p.add_argument("--time-end", type=float, default=None,
                   help="s: the coupled runs' last time, in place of their file's")
    p.add_argument("--poll", type=float, default=60.0, help=argparse.SUPPRESS)
    a = p.parse_args(argv)
    if a.time_end is not None and not a.time_end > 0:
        p.error(f"--time-end must be positive (got {a.time_end})")
    RUNS_HOME.mkdir(parents=True, exist_ok=True)
    log = open(RUNS_HOME / f"lane-{a.runs[0]}.log", "a")

    def say(text):
        stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
        log.write(f"{stamp} {text}\n")
        log.flush()

    def call(args):
        return subprocess.run([sys.executable] + args, stdout=subprocess.PIPE,
                              stderr=log, text=True)

    for other in a.after:
        # The other lane's packing holds both cores until it has finished (or, on 2
        # ranks, this lane's packing waits for the other lanes' runs).
        say(f"waiting for {other} to finish")
        while not (RUNS_HOME / other / "finished").exists():
            time.sleep(a.poll)
        say(f"{other} has finished")
    def time_end(run):
        if a.time_end is not None:
            return a.time_end
        return campaign.RUNS_BY_NAME[run].particle.time_end

    def finished(run):
        if (RUNS_HOME / run / "finished").exists():
            say(f"{run}: finished, skipped")
            return True
        return False

    def analyse(run):
        """The protocol's state at the run's simulated time; True when it is done."""
        out = call([str(HERE / "analyse_run.py"), run, "--no-frames"])
        state = json.loads(out.stdout)["row"]["state"] if out.returncode == 0 else "?"
        say(f"{run}: at {simulated(run):.3f} s, state {state}")
        if state == "averaged" or simulated(run) >= time_end(run) - 1e-9:
            # The frames' analyses at once, while the folder is surely there (a session
            # may find it gone): channelling, radial profiles, what carries the bed,
            # mixing, and the slip the particles see. `finished` comes after them: a
            # lane waiting `--after` this run would otherwise start beside them, one
            # process more than there are cores.
            for script in ("analyse_run.py", "slip_deficit.py"):
                code = call([str(HERE / script), run]).returncode
                say(f"{run}: {script} with the frames, exit {code}")
            (RUNS_HOME / run / "finished").write_text(
                f"{state} at {simulated(run):.3f} s\n")
            return True
        return False

    def chunk(run):
        """One chunk of the run; False when it stopped with an error."""
        begin = checkpoint_time(run)
        target = min(begin + a.chunk, time_end(run))
        say(f"{run}: from {begin:.3f} s to {target:.3f} s")
        if call([str(HERE / "run_case.py"), run, "--time-end", repr(target), "--ranks",
                 str(a.ranks)]).returncode:
            say(f"{run}: stopped with an error (see its log.txt); the lane ends")
            return False
        return True

    def start(run):
        """A run continued from an earlier lane is analysed first: it may be done
        already (its last chunk ended with the lane, or the protocol changed since).
        True while it still needs chunks."""
        return not (simulated(run) > 0 and analyse(run))

    def pack(run):
        say(f"{run}: start or continue")
        if call([str(HERE / "run_case.py"), run, "--ranks",
                 str(a.packing_ranks)]).returncode != 0:
            say(f"{run}: stopped with an error (see its log.txt); the lane ends")
            return False
        return True

    if a.rotate:
        # The packings first, then one chunk of each coupled run in turn, so that runs
        # that all need many sessions advance together.
        for run in a.runs:
            if run in PACKINGS and not finished(run) and not pack(run):
                return 1
        turns = [r for r in a.runs if r not in PACKINGS and not finished(r) and start(r)]
        while turns:
            for run in list(turns):
                if not chunk(run):
                    return 1
                if analyse(run):
                    turns.remove(run)
        return 0
    for run in a.runs:
        if finished(run):
            continue
        if run in PACKINGS:
            if not pack(run):
                return 1
            continue
        if not start(run):
            continue
        while True:
            if not chunk(run):
                return 1
            if analyse(run):
                break
    return 0


if __name__ == "__main__":
    sys.exit(main())
