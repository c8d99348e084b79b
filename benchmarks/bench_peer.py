"""Benchmark: the moving-force check against the open peer BeamDyn, side by side in one run.

Case (issue 13): a continuous 2 × 20 m bridge, m = 15 t/m, EI = 2.4317e10 N m², 1 % damping,
all ten HSLM-A trains at 101 speeds, 150–400 km/h in steps of 2.5 km/h (1010 passages).

* **BeamDyn** (the KTH web tool, JavaScript, run under Node.js from a checkout given by
  ``--beamdyn DIR``, e.g. the directory of ``git clone https://github.com/addeKTH/BeamDyn``):
  its GUI's defaults — 1 m elements, 3 modes up to 30 Hz, static correction on, section
  forces off — its model, its dynamic run of each train over the speed list and its static
  run, serially, timed inside Node (its start-up left out). The driver is written here; it
  only calls the modules' exported functions.
* **ttbi, in process:** :func:`solver.moving_force.check.run_eurocode_check` on the same
  bridge (default modes, 4 here; the resonance refinement adds about 620 passages; design
  load effects, LM71 and the static HSLM envelopes), the numba cache warm.
* **ttbi, command line:** ``ttbi check CASE --json`` of the same case as a case file, minus
  ``ttbi --version`` (wall time of the processes: the imports of numpy, scipy and numba
  count here, as the first table of issue 13 measured when ``--version`` imported them too).
* **ttbi, command line after its start-up:** ``ttbi check CASE --json`` (the command's
  ``main``) in a fresh process after a one-passage run of the same bridge, as
  ``benchmarks/bench_cli_check.py`` measures it (issue 13's "startup excluded").

The four take turns ``--reps`` times, so that the load of a shared machine falls on all
alike; the best and the median of each are printed, in ms per passage of the 1010 coarse
passages and of the passages run, with the ratios to the peer (of the best times, of the
medians, and the median of each turn's ratio).

Run: ``python -m benchmarks.bench_peer --beamdyn DIR [--reps N]``.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks.bench_check_scaling import check_input
from benchmarks.bench_moving_force import machine
from benchmarks.bench_startup import wall_time

DRIVER = """
const dir = process.argv[2], reps = Number(process.argv[3]);
const BD = require(dir + '/beamdyn2d.js'), BS = require(dir + '/beamstat2d.js');
const TL = require(dir + '/trainloads.js');
const v = []; for (let k = 0; k <= 100; k++) v.push(150 + 2.5 * k);
const geo = {L: [20, 20], m: 15e3, EI: 2.4317e10, dL: 1, bc: [[0, 1], [20, 1], [40, 1]],
             Nmod: 3, fmax: 30};
const ms = (t) => Number(process.hrtime.bigint() - t) / 1e6;
for (let r = 0; r < reps; r++) {
  let t = process.hrtime.bigint();
  const m = BD.buildModel(geo);
  const tModel = ms(t);
  const inp = Object.assign({}, geo, {xi: 1.0, W: 0, fs: m.fs, t_fr: m.t_fr,
                                      statCorr: true, secForces: false});
  const trains = TL.buildTrains('HSLM-A', 20);
  t = process.hrtime.bigint();
  let n = 0;
  for (const tr of trains) { BD.runTrain(m, inp, tr, v, v); n += v.length; }
  const tDyn = ms(t);
  t = process.hrtime.bigint();
  BS.run(Object.assign({}, inp, {F_train: trains, v: v}));
  const tStat = ms(t);
  console.log(JSON.stringify({model: tModel, dyn: tDyn, stat: tStat, passages: n,
                              modes: m.f.length}));
}
"""

CASE = """[project]
name = "Benchmark 2 x 20 m"

[bridge]
spans = [20.0, 20.0]
EI = 2.4317e10
mass = 15000
damping = 0.01
material = "prestressed"

[analysis]
trains = ["HSLM-A"]
speed_kmh = { min = 150, max = 400, step = 2.5 }
line_speed_kmh = 300
track = "slab"
comfort = "very good"
"""


def _peer(beamdyn: Path, driver: Path) -> dict[str, float]:
    out = subprocess.run(
        ["node", str(driver), str(beamdyn.resolve()), "1"],
        capture_output=True,
        text=True,
        check=True,
    )
    return dict(json.loads(out.stdout.strip().splitlines()[-1]))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--beamdyn", type=Path, required=True, help="a checkout of BeamDyn")
    ap.add_argument("--reps", type=int, default=5)
    args = ap.parse_args()
    if shutil.which("node") is None:
        sys.exit("node (Node.js) is needed to run BeamDyn")
    if not (args.beamdyn / "beamdyn2d.js").is_file():
        sys.exit(f"{args.beamdyn}: no beamdyn2d.js there (expected a checkout of BeamDyn)")

    from benchmarks.bench_cli_check import ONE_PASSAGE, _phases  # it imports CASE from here
    from solver.moving_force.check import run_eurocode_check

    inp = check_input()  # the base case of bench_check_scaling: this case
    res = run_eurocode_check(inp)  # compile (numba cache) and warm up
    n_run = int(res.sweep.computed.sum())
    n_coarse = len(inp.trains) * len(inp.speeds)
    ttbi = [sys.executable, "-m", "ttbi_excel.cli.main"]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        driver = work / "driver.js"
        driver.write_text(DRIVER, encoding="utf-8")
        case = work / "case.toml"
        case.write_text(CASE, encoding="utf-8")
        (work / "one.toml").write_text(ONE_PASSAGE, encoding="utf-8")
        cli = [*ttbi, "check", str(case), "--json", "-q", "-o", str(work / "out")]
        wall_time(cli, work)  # the case's first run
        peer: list[dict[str, float]] = []
        inproc: list[float] = []
        end_to_end: list[float] = []
        after: list[float] = []
        for _ in range(args.reps):
            peer.append(_peer(args.beamdyn, driver))
            t0 = time.perf_counter()
            run_eurocode_check(inp)
            inproc.append(time.perf_counter() - t0)
            end_to_end.append(wall_time(cli, work) - wall_time([*ttbi, "--version"], work))
            phases = _phases(sys.executable, work)
            assert int(phases[4]) == n_run, "the case file and check_input() differ"
            after.append(phases[2])
    p_total = [1e-3 * (r["model"] + r["dyn"] + r["stat"]) for r in peer]
    p_dyn = [1e-3 * r["dyn"] for r in peer]
    print(f"machine: {machine()}; {_dt.date.today().isoformat()}")
    print(
        f"case: 2 x 20 m, {len(inp.trains)} HSLM-A trains x {len(inp.speeds)} speeds = "
        f"{n_coarse} passages (ttbi runs {n_run} with the resonance refinement; "
        f"BeamDyn {int(peer[0]['passages'])}, {int(peer[0]['modes'])} modes)"
    )

    def row(name: str, t: list[float], n: int) -> tuple[float, float]:
        best, med = min(t), float(np.median(t))
        print(
            f"{name:44s} best {best:6.3f} s, median {med:6.3f} s; per passage best "
            f"{best / n * 1e3:.3f} ms (of {n})"
            + (f", {best / n_coarse * 1e3:.3f} ms of {n_coarse}" if n != n_coarse else "")
        )
        return best, med

    pb, pm = row("BeamDyn: model + dynamic + static", p_total, n_coarse)
    row("BeamDyn: dynamic runs only", p_dyn, n_coarse)
    ib, im = row("ttbi run_eurocode_check, in process", inproc, n_run)
    eb, em = row("ttbi check --json minus ttbi --version", end_to_end, n_run)
    ab, am = row("ttbi check --json after its start-up", after, n_run)

    def turns(t: list[float]) -> float:
        return float(np.median([p / x for p, x in zip(p_total, t, strict=True)]))

    print(
        f"whole job, peer / ttbi: in process {pb / ib:.1f} (best), {pm / im:.1f} (median), "
        f"{turns(inproc):.1f} (the turns' median); command line {pb / eb:.1f}, {pm / em:.1f}; "
        f"after its start-up {pb / ab:.1f}, {pm / am:.1f}, {turns(after):.1f}"
    )
    per = n_run / n_coarse  # a passage of the peer's against one of ttbi's
    print(
        f"per passage, peer (of {n_coarse}) / ttbi (of {n_run}): in process "
        f"{pb / ib * per:.1f} (best), {pm / im * per:.1f} (median), {turns(inproc) * per:.1f} "
        f"(the turns' median); command line {pb / eb * per:.1f}; after its start-up "
        f"{pb / ab * per:.1f}, {pm / am * per:.1f}, {turns(after) * per:.1f}"
    )


if __name__ == "__main__":
    main()
