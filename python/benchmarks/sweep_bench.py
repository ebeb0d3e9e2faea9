"""Sweep throughput of the sphblast package: cases per second with 1 and 2 dask worker processes,
and the package's per-case overhead over a bare fmpy loop (FMU2Slave, one instance per case,
the FMU unzipped once), on the same cases. Not a test: it measures and writes a report.

    python python/benchmarks/sweep_bench.py [--cases 12] [--particles 300] [--repeat 2]
                                            [--write docs/benchmarks/sweep.md]

Each case is the FMU's default experiment (the planar charge scene, 70 communication steps) at
`--particles` with its own charge_energy, about 1.5-2 s on an idle core. The cluster start is
timed apart and left out of cases/s; the sweeps write their Parquet file as in real use.
"""

from __future__ import annotations

import argparse
import datetime as dt
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

import sphblast  # noqa: E402
from sphblast import fmu as F  # noqa: E402
from sphblast import sweeps as S  # noqa: E402


def bare_loop(path: str, cases: list[dict], stop: float, step: float) -> tuple[float, float, list[list[float]], float]:
    """Return (seconds, CPU seconds, final Real outputs per case, seconds of one 1-step run) of
    a plain fmpy loop: FMU2Slave per case, set, initialise, doStep to stop, getReal, free."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(path)
    d = extract(path)
    vr = {v.name: v for v in md.modelVariables}
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]

    def one(case: dict, t_stop: float) -> list[float]:
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="bare")
        s.instantiate()
        s.setupExperiment(startTime=0.0, stopTime=t_stop)
        for k, x in case.items():
            v = vr[k]
            if v.type == "Real":
                s.setReal([v.valueReference], [x])
            else:
                s.setInteger([v.valueReference], [x])
        s.enterInitializationMode()
        s.exitInitializationMode()
        t, n = 0.0, 0
        while not (t > t_stop or math.isclose(t, t_stop)):
            nxt = (n + 1) * step
            if nxt > t_stop and not math.isclose(nxt, t_stop):
                nxt = t_stop
            s.doStep(currentCommunicationPoint=t, communicationStepSize=nxt - t)
            t, n = nxt, n + 1
        y = s.getReal(outs)
        s.terminate()
        s.freeInstance()
        return y

    t0 = time.perf_counter()
    one(cases[0], step)
    fixed = time.perf_counter() - t0
    t0, c0 = time.perf_counter(), time.process_time()
    ys = [one(c, stop) for c in cases]
    return time.perf_counter() - t0, time.process_time() - c0, ys, fixed


class TimedTask(S.FmuTask):
    """FmuTask that also returns the seconds each case took inside its worker (the package's
    run path: unzipped-FMU lookup, FMU2Slave, stepping, outputs), as column worker_seconds."""

    def columns(self) -> list[str]:
        return [*super().columns(), "worker_seconds"]

    def run(self, case: dict, dirs: dict) -> dict:
        t0 = time.perf_counter()
        r = super().run(case, dirs)
        r["worker_seconds"] = time.perf_counter() - t0
        return r


def package_sweep(cases: list[dict], workers: int, out: Path) -> tuple[float, float, float, float, "object"]:
    """Return (sweep seconds, CPU seconds of the workers and of this process (client and
    scheduler), cluster start seconds, first-sweep seconds, frame) of sphblast.sweep on a
    LocalCluster of `workers` single-threaded worker processes (started and warmed by a
    one-case sweep before the clock runs)."""
    t0 = time.perf_counter()
    client, to_close = S.local_cluster(workers)  # what sweep(client=None) starts
    client.wait_for_workers(workers)
    start = time.perf_counter() - t0
    try:
        # The first sweep on new workers also pays their first imports, the FMU's first unzip and
        # library load: timed apart (a one-step case), so that the timed sweep shows the
        # per-case cost of a running cluster.
        t0 = time.perf_counter()
        client.run(__import__, "sphblast.sweeps")
        sphblast.sweep([{"particles": cases[0]["particles"], "charge_energy": 1e8 + i} for i in range(2 * workers)],
                       client=client, stop_time=5e-6, step=5e-6, progress=False)
        warm = time.perf_counter() - t0
        out.unlink(missing_ok=True)
        w0 = client.run(time.process_time)
        t0, c0 = time.perf_counter(), time.process_time()
        df = sphblast.sweep(cases, client=client, out=out, task=TimedTask.of(), progress=False)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        w1 = client.run(time.process_time)
        return wall, cpu + sum(w1[w] - w0[w] for w in w0), start, warm, df
    finally:
        for x in to_close:
            x.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", type=int, default=12)
    ap.add_argument("--particles", type=int, default=300)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--write", help="write the report (markdown) to this file")
    a = ap.parse_args()
    path = str(sphblast.find_fmu())
    mdl = F.model(path)
    stop, step = mdl.experiment(None, None)
    energies = np.linspace(0.8e8, 1.2e8, a.cases)
    cases = [{"particles": a.particles, "charge_energy": float(e)} for e in energies]
    real_outs = [n for n in mdl.outputs if mdl.variables[n].type == "Real"]
    load0 = os.getloadavg()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "bench.parquet"
        for r in range(a.repeat):
            tb, cb, ys, fixed = bare_loop(path, cases, stop, step)
            t1, c1, s1, f1, df1 = package_sweep(cases, 1, out)
            t2, c2, s2, f2, df2 = package_sweep(cases, 2, out)
            ref = np.array(ys)
            for df in (df1, df2):  # the same bits as the bare loop, whatever the worker count
                assert np.array_equal(df[real_outs].to_numpy(np.float64).view(np.uint64), ref.view(np.uint64))
            t0 = time.perf_counter()
            S._write(df2, out)
            tw = time.perf_counter() - t0
            rows.append(dict(bare=tb, one=t1, two=t2, cbare=cb, cone=c1, ctwo=c2, start1=s1, start2=s2, first1=f1, first2=f2, write=tw,
                             in1=float(df1["worker_seconds"].sum()), in2=float(df2["worker_seconds"].sum()),
                             fixed=fixed, load=os.getloadavg()[0]))
            print(f"run {r + 1}: bare {tb:.2f} s ({cb:.2f} CPU s), 1 worker {t1:.2f} s ({c1:.2f}), 2 workers {t2:.2f} s "
                  f"({c2:.2f}) (cluster starts {s1:.1f}/{s2:.1f} s), load {rows[-1]['load']:.2f}", flush=True)
    load1 = os.getloadavg()
    best = {k: min(r[k] for r in rows) for k in rows[0]}
    b1 = min(rows, key=lambda r: r["one"])
    b2 = min(rows, key=lambda r: r["two"])
    n = len(cases)
    rate1, rate2, rate_b = n / best["one"], n / best["two"], n / best["bare"]
    over = best["one"] / best["bare"] - 1
    med_speed = float(np.median([r["one"] / r["two"] for r in rows]))
    med_over = float(np.median([r["one"] / r["bare"] - 1 for r in rows]))
    best_share = max(r["cbare"] / r["bare"] for r in rows)
    cover1, cover2 = best["cone"] / best["cbare"] - 1, best["ctwo"] / best["cbare"] - 1
    model = next((ln.split(":", 1)[1].strip() for ln in subprocess.run(["lscpu"], capture_output=True, text=True)
                  .stdout.splitlines() if ln.startswith("Model name")), platform.processor())
    cmd = (f"python python/benchmarks/sweep_bench.py --cases {a.cases} --particles {a.particles} --repeat {a.repeat}"
           " --write docs/benchmarks/sweep.md")
    table = "\n".join(
        f"| {i + 1} | {r['bare']:.2f} ({r['cbare']:.2f}) | {r['one']:.2f} ({r['cone']:.2f}) | {r['two']:.2f} "
        f"({r['ctwo']:.2f}) | {r['start1']:.1f} / {r['start2']:.1f} | {r['load']:.2f} |"
        for i, r in enumerate(rows))
    report = f"""# Sweep throughput of the Python package (sphblast.sweep)

Measured {dt.datetime.now(dt.timezone.utc):%Y-%m-%d %H:%M} UTC on a {os.cpu_count()}-core VM ({model}),
Python {platform.python_version()}; load average {load0[0]:.2f} before, {load1[0]:.2f} after
(the machine is shared with Rust builds: the best of {a.repeat} runs counts).

Reproduce (repository root, after `cargo fmu` and `pip install ./python`):

    {cmd}

{n} cases: the FMU's default experiment (planar charge scene, t = 0 to {stop:g} s in {step:g} s
communication steps) at particles = {a.particles}, charge_energy = 0.8e8 ... 1.2e8 J/m2, one
FMU instance per case, threads = 1. Every sweep's outputs are checked bit for bit against the
bare loop's.

| | cases/s | s/case |
| --- | --- | --- |
| bare fmpy loop (serial, one process) | {rate_b:.3f} | {1 / rate_b:.3f} |
| sweep, 1 worker process | {rate1:.3f} | {1 / rate1:.3f} |
| sweep, 2 worker processes | {rate2:.3f} | {1 / rate2:.3f} |

- speed-up 2 workers / 1 worker: **{rate2 / rate1:.2f}x** (goal >= 1.8x); median of the
  runs' own ratios (each run's sweeps back to back, so under similar load): {med_speed:.2f}x
- per-case overhead of the package over the bare loop, wall clock: **{100 * over:+.1f} %**
  ({(best['one'] - best['bare']) / n * 1e3:+.0f} ms per case; goal <= 5 %); median of the runs'
  own ratios: {100 * med_over:+.1f} %
- the same in CPU time (every worker process plus the client and scheduler process, against the
  bare loop's process; less sensitive to the other load on the machine): **{100 * cover1:+.1f} %**
  with 1 worker, **{100 * cover2:+.1f} %** with 2

The bare loop got {best_share:.0%} of a core (its CPU seconds over its wall seconds, best run):
below about 95 % the machine was busy with other work and the wall-clock figures, the speed-up
above all, measure that contention as much as the package.

Each run (seconds for the {n} cases, CPU seconds in brackets; the cluster start and
the first sweep on the new workers left out of the sweep times; load average after the run):

| run | bare | 1 worker | 2 workers | cluster start (1 / 2 workers) | load |
| --- | --- | --- | --- | --- | --- |
{table}

Where the time goes, besides the FMU's own stepping:
- the FMU's fixed cost per case (instantiate, initialise, one step, free; in both loops):
  {best['fixed'] * 1e3:.0f} ms;
- one Parquet write of the whole {n}-row result (atomic: temporary file, fsync, rename), done
  after every batch of finished cases: {best['write'] * 1e3:.0f} ms;
- the LocalCluster start (not in cases/s; paid once per sweep with `client=None`):
  {best['start1']:.1f} s for 1 worker, {best['start2']:.1f} s for 2;
- the first sweep on new workers (a one-step case per worker, twice; the workers' first imports, the FMU's
  first unzip and library load; not in cases/s, paid once per cluster):
  {best['first1']:.2f} s for 1 worker, {best['first2']:.2f} s for 2;
- inside the worker a case took {b1['in1'] / n:.3f} s on average (1 worker; {b2['in2'] / n:.3f} s with 2),
  against {b1['bare'] / n:.3f} s in the bare loop of the same run (the run with the fastest
  1-worker sweep);
- everything between the cases (dask dispatch and result collection, the FMU's shipping, the
  Parquet rewrites on the client): 1-worker sweep
  wall time minus the time inside the worker, {(b1['one'] - b1['in1']) / n * 1e3:.0f} ms per case in that run.

The sweeps run `FmuTask` wrapped to time each case inside its worker (two `perf_counter`
calls per case; `TimedTask` in the script).
"""
    print(report)
    if a.write:
        Path(a.write).parent.mkdir(parents=True, exist_ok=True)
        Path(a.write).write_text(report)


if __name__ == "__main__":
    main()
