"""The sphblast Python package (python/): simulate() against fmpy's simulate_fmu, parameter
errors, and sweeps on real dask processes: a scheduler and two workers started here on
localhost (`python -m dask scheduler` / `dask worker ADDRESS --nthreads 1 --nworkers 1`, x2).

The sweeps must equal the serial runs bit for bit, whatever the worker count and order, also
when a worker process is killed in the middle; resume must not rerun finished cases; a bad grid
value must be refused before anything runs and leave the results file alone.

The package is imported from the source tree (python/src, also on the workers' PYTHONPATH),
so the tests see the current source even before `pip install ./python`.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import psutil
import pytest
from fmpy import simulate_fmu

SRC = Path(__file__).resolve().parent.parent / "python" / "src"
sys.path.insert(0, str(SRC))

import sphblast  # noqa: E402
from sphblast.sweeps import expand  # noqa: E402

# Cheap cases: the Sod tube with 100-200 particles to t = 0.2 (a few hundredths of a second each).
STOP, STEP = 0.2, 0.02
GRID = {"scene": ["sod"], "particles": [100, 150, 200], "riemann_solver": ["llf", "hll", "hllc"],
        "cfl": [0.2, 0.3]}  # 18 cases


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(SRC), *filter(None, [env.get("PYTHONPATH")])])
    return env


def _kill_group(p: subprocess.Popen) -> None:
    """End a process started here with start_new_session, and its children (same group)."""
    if p.poll() is None:
        try:
            os.killpg(p.pid, signal.SIGTERM)
            p.wait(10)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            pass
    try:
        os.killpg(p.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    p.wait(10)


class Cluster:
    """A dask scheduler and `workers` worker processes (each under its nanny) on localhost."""

    def __init__(self, tmp: Path, workers: int = 2):
        self.procs: list[subprocess.Popen] = []
        sched_file = tmp / "scheduler.json"
        dask = [sys.executable, "-m", "dask"]
        self.log = open(tmp / "dask.log", "ab")
        kw = dict(env=_env(), start_new_session=True, stdout=subprocess.DEVNULL, stderr=self.log)
        try:
            self.procs.append(subprocess.Popen(dask + ["scheduler", "--host", "127.0.0.1", "--port", "0",
                                                      "--no-dashboard", "--scheduler-file", str(sched_file)], **kw))
            deadline = time.monotonic() + 60
            while not sched_file.exists():
                assert self.procs[0].poll() is None, (tmp / "dask.log").read_text()
                assert time.monotonic() < deadline, "no scheduler after 60 s"
                time.sleep(0.1)
            time.sleep(0.2)
            self.address = json.loads(sched_file.read_text())["address"]
            for _ in range(workers):
                self.procs.append(subprocess.Popen(dask + ["worker", self.address, "--nthreads", "1", "--nworkers", "1",
                                                          "--host", "127.0.0.1", "--no-dashboard"], **kw))
            from dask.distributed import Client

            self.client = Client(self.address, timeout=60)
            self.client.wait_for_workers(workers, timeout=60)
        except BaseException:
            self.close()
            raise

    def close(self) -> None:
        if getattr(self, "client", None) is not None:
            self.client.close()
        for p in reversed(self.procs):
            _kill_group(p)
        self.log.close()


@pytest.fixture(scope="module")
def cluster(tmp_path_factory, fmu):
    c = Cluster(tmp_path_factory.mktemp("dask"))
    try:
        yield c
    finally:
        c.close()


def _outputs(fmu: str) -> list[str]:
    return sphblast.model(fmu).outputs


def _serial(fmu: str, cases: list[dict], stop: float = STOP, step: float = STEP) -> pd.DataFrame:
    """The final outputs of each case through sphblast.simulate, one row per case."""
    return pd.DataFrame([sphblast.simulate(fmu, stop_time=stop, step=step, **c).attrs["final"] for c in cases])


def _assert_same_bits(a: pd.DataFrame, b: pd.DataFrame, cols: list[str]) -> None:
    assert len(a) == len(b) > 0
    for c in cols:
        x, y = np.asarray(a[c], dtype=np.float64), np.asarray(b[c], dtype=np.float64)
        assert x.view(np.uint64).tolist() == y.view(np.uint64).tolist(), c


def test_simulate_equals_simulate_fmu_and_takes_item_names(fmu):
    df = sphblast.simulate(fmu, stop_time=STOP, step=STEP, scene="sod", riemann_solver="hll", particles=120,
                           **{"probe[1].position": 0.7})
    r = simulate_fmu(fmu, start_values={"scene": 1, "riemann_solver": 2, "particles": 120, "probe[1].position": 0.7},
                     stop_time=STOP, output_interval=STEP)
    assert df.index.to_numpy().tolist() == r["time"].tolist()
    outs = _outputs(fmu)
    assert list(df.columns) == outs and "probe[8].negative_duration" in outs
    for n in outs:
        assert np.array_equal(df[n].to_numpy(), r[n]), n
    assert df.attrs["final"] == {n: r[n][-1] for n in outs}
    assert df.attrs["parameters"]["scene"] == "sod"
    # The integer form of an item is the same run.
    again = sphblast.simulate(fmu, stop_time=STOP, step=STEP, scene=1, riemann_solver=2, particles=120,
                              **{"probe[1].position": 0.7})
    assert again.attrs["final"] == df.attrs["final"]
    # The default experiment (DefaultExperiment of the model description) when none is given.
    md = sphblast.model(fmu)
    assert md.stop_time is not None and md.experiment(None, None) == (md.stop_time, md.step)


@pytest.mark.parametrize("params, words", [
    ({"scene": "sodd"}, ["scene", "sod (1)", "free_air (15)"]),
    ({"scene": 99}, ["scene", "one of"]),
    ({"riemann_solver": "roe"}, ["riemann_solver", "hllc (4)"]),
    ({"particles": 1}, ["particles", "[2, 10000000]"]),
    ({"particles": 0}, ["particles", "-1 or in [2, 10000000]"]),
    ({"particles": 2.5}, ["particles", "integer"]),
    ({"cfl": 1.5}, ["cfl", "(0, 1]"]),
    # FMI's min is inclusive; the FMU's vendor annotation says 0 itself is refused.
    ({"cfl": 0.0}, ["cfl", "(0, 1]"]),
    ({"gamma": 1.0}, ["gamma", "(1, 10]"]),
    ({"charge.mass": 0.0}, ["charge.mass", "(0, inf)"]),
    ({"cfl": float("nan")}, ["cfl"]),
    ({"total_energy": 1.0}, ["total_energy", "output"]),
    ({"no_such": 1.0}, ["no_such", "not a variable"]),
])
def test_bad_parameters_name_the_parameter_and_what_it_takes(fmu, params, words):
    with pytest.raises(sphblast.ParameterError) as e:
        sphblast.simulate(fmu, **params)
    for w in words:
        assert w in str(e.value), (w, str(e.value))


def test_a_warning_of_the_fmu_is_a_python_warning(fmu):
    """The FMU's fmi2Warning messages (here a shock tube whose light side starts 171x coarser)
    reach the caller as FmuWarning after the run, which is not changed by them."""
    with pytest.warns(sphblast.FmuWarning, match="171.499x farther apart"):
        df = sphblast.simulate(fmu, stop_time=0.05, step=0.05, scene="riemann", particles=50, **{"right.density": 3.4e-5})
    assert np.isfinite(df["total_energy"]).all()
    with warnings.catch_warnings():
        warnings.simplefilter("error", sphblast.FmuWarning)
        sphblast.simulate(fmu, stop_time=0.05, step=0.05, scene="sod", particles=50)


def test_find_fmu(fmu, monkeypatch, tmp_path):
    monkeypatch.setenv("SPHBLAST_FMU", str(tmp_path / "none.fmu"))
    with pytest.raises(FileNotFoundError, match="none.fmu"):
        sphblast.find_fmu()
    monkeypatch.setenv("SPHBLAST_FMU", fmu)
    assert sphblast.find_fmu() == Path(fmu).resolve()


def test_a_failing_case_is_reported_not_dropped(fmu, cluster):
    # A radial geometry on a planar scene: the FMU refuses it at initialisation.
    grid = [{"scene": "sod", "particles": 100}, {"scene": "sod", "particles": 100, "geometry": "spherical"}]
    with pytest.warns(UserWarning, match="1 of 2 cases failed"):
        df = sphblast.sweep(grid, client=cluster.address, fmu=fmu, stop_time=STOP, step=STEP)
    assert df["status"].tolist() == ["ok", "error"]
    assert "geometry" in df["error"].iloc[1] and "planar" in df["error"].iloc[1], df["error"].iloc[1]
    # The parameter values as given: the first case leaves geometry at its start value, "default"
    # (the scene's own, planar for sod).
    assert df["geometry"].tolist() == ["default", "spherical"]
    assert np.isnan(df["total_energy"].iloc[1]) and np.isfinite(df["total_energy"].iloc[0])


def test_back_to_back_sweeps_on_one_client(fmu, cluster, tmp_path):
    # The FMU is scattered afresh by every sweep; a key shared between sweeps (content hash) was
    # released by one sweep while the next scattered it, which cancelled the next one's cases.
    for i in range(4):
        grid = [{"scene": "sod", "particles": 100 + 10 * i}, {"scene": "sod", "particles": 101 + 10 * i}]
        df = sphblast.sweep(grid, client=cluster.client, out=tmp_path / f"b{i}.parquet", fmu=fmu, stop_time=STOP,
                            step=STEP)
        assert (df["status"] == "ok").all(), df["error"].tolist()


def test_sweep_on_a_cluster_equals_serial_and_local_cluster_bitwise(fmu, cluster, tmp_path):
    cases = expand(GRID)
    assert len(cases) == 18
    out = tmp_path / "sweep.parquet"
    df = sphblast.sweep(GRID, client=cluster.address, out=out, fmu=fmu, stop_time=STOP, step=STEP)
    outs = _outputs(fmu)
    # One row per case, in grid order, with the parameters, the settings and every output.
    assert len(df) == 18 and df["case"].is_unique
    assert df[list(GRID)].to_dict("records") == cases
    assert (df["stop_time"] == STOP).all() and (df["step"] == STEP).all() and (df["status"] == "ok").all()
    ref = _serial(fmu, cases)
    _assert_same_bits(df, ref, outs)
    # The workers really computed: a cheaper and a dearer case differ.
    assert df["step_count"].nunique() > 1
    # The Parquet file holds the same values.
    _assert_same_bits(pd.read_parquet(out), df, outs)
    # Reversed grid order: the same values by case key.
    rev = sphblast.sweep(cases[::-1], client=cluster.address, fmu=fmu, stop_time=STOP, step=STEP)
    assert rev["case"].tolist() == df["case"].tolist()[::-1]
    _assert_same_bits(rev.iloc[::-1].reset_index(drop=True), df, outs)
    # client=None: a LocalCluster of one single-threaded worker process per core.
    local = sphblast.sweep(GRID, fmu=fmu, stop_time=STOP, step=STEP)
    assert local["case"].tolist() == df["case"].tolist()
    _assert_same_bits(local, df, outs)


def test_resume_runs_only_the_missing_cases(fmu, cluster, tmp_path):
    out = tmp_path / "resume.parquet"
    first = {**GRID, "particles": [100]}  # 6 of the 18 cases
    sphblast.sweep(first, client=cluster.address, out=out, fmu=fmu, stop_time=STOP, step=STEP)
    # Mark the stored results: a rerun would overwrite the mark with the real value.
    stored = pd.read_parquet(out)
    assert len(stored) == 6
    stored["total_energy"] = -1.0
    stored.to_parquet(out, index=False)
    df = sphblast.sweep(GRID, client=cluster.address, out=out, fmu=fmu, stop_time=STOP, step=STEP)
    assert len(df) == 18 and df["case"].is_unique
    old = df["particles"] == 100
    assert (df.loc[old, "total_energy"] == -1.0).all(), "finished cases were rerun"
    assert (df.loc[~old, "total_energy"] > 0).all()
    ref = _serial(fmu, expand(GRID))
    _assert_same_bits(df[~old], ref[~old.to_numpy()], [o for o in _outputs(fmu)])
    saved = pd.read_parquet(out)
    assert sorted(saved["case"]) == sorted(df["case"]) and len(saved) == 18
    # A resume of a complete file needs no scheduler (nothing to run) and leaves the file alone.
    before = out.read_bytes()
    again = sphblast.sweep(GRID, client="tcp://127.0.0.1:1", out=out, fmu=fmu, stop_time=STOP, step=STEP)
    pd.testing.assert_frame_equal(again, df)
    assert out.read_bytes() == before


def test_a_bad_grid_value_is_refused_before_anything_runs(fmu, cluster, tmp_path):
    out = tmp_path / "bad.parquet"
    sphblast.sweep({"scene": ["sod"], "particles": [100, 120]}, client=cluster.address, out=out, fmu=fmu,
                   stop_time=STOP, step=STEP)
    before = out.read_bytes()

    def transitions(dask_scheduler=None) -> int:
        return dask_scheduler.transition_counter

    n0 = cluster.client.run_on_scheduler(transitions)
    bad = {"scene": ["sod"], "particles": [100, 150, 200], "cfl": [0.2, 0.0]}
    with pytest.raises(sphblast.ParameterError) as e:
        sphblast.sweep(bad, client=cluster.address, out=out, fmu=fmu, stop_time=STOP, step=STEP)
    msg = str(e.value)
    assert "cfl = 0.0" in msg and "(0, 1]" in msg and "nothing run" in msg, msg
    assert out.read_bytes() == before, "the results file was touched"
    assert cluster.client.run_on_scheduler(transitions) == n0, "something was submitted"


def test_killing_a_worker_mid_sweep_loses_and_repeats_nothing(fmu, tmp_path):
    cluster = Cluster(tmp_path, workers=2)
    try:
        # Dearer cases (about 0.1-0.3 s each) so that the kill lands in the middle.
        grid = {"scene": ["sod"], "particles": [800, 1000, 1200, 1400], "riemann_solver": ["llf", "hll"],
                "cfl": [0.2, 0.3]}  # 16 cases
        cases = expand(grid)
        out = tmp_path / "fault.parquet"
        killed: dict[str, int] = {}

        def killer() -> None:
            from dask.distributed import Client

            with Client(cluster.address, timeout=30) as c:
                deadline = time.monotonic() + 60
                while time.monotonic() < deadline:
                    try:
                        done = len(pd.read_parquet(out)) if out.exists() else 0
                    except Exception:  # noqa: BLE001 -- never a half-written file (atomic rename) but be safe
                        done = 0
                    busy = [w for w, ts in c.processing().items() if ts]
                    if done >= 2 and busy:
                        pid = c.run(os.getpid, workers=[busy[0]])[busy[0]]
                        os.kill(pid, signal.SIGKILL)
                        killed.update(pid=pid, done=done)
                        return
                    time.sleep(0.02)

        t = threading.Thread(target=killer)
        t.start()
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            df = sphblast.sweep(grid, client=cluster.address, out=out, fmu=fmu, stop_time=0.25, step=0.05)
        t.join()
        assert not [w for w in caught if "cases failed" in str(w.message)], [str(w.message) for w in caught]
        assert killed, "the worker was not killed"
        assert killed["done"] < len(cases), killed
        try:  # gone, or a zombie not yet reaped by its nanny
            assert psutil.Process(killed["pid"]).status() == psutil.STATUS_ZOMBIE
        except psutil.NoSuchProcess:
            pass
        assert len(df) == 16 and df["case"].is_unique and (df["status"] == "ok").all()
        assert df[list(grid)].to_dict("records") == cases
        saved = pd.read_parquet(out)
        assert len(saved) == 16 and saved["case"].is_unique
        ref = _serial(fmu, cases, stop=0.25, step=0.05)
        _assert_same_bits(df, ref, _outputs(fmu))
    finally:
        cluster.close()


def test_console_script_runs_a_toml_grid(fmu, cluster, tmp_path):
    grid = tmp_path / "grid.toml"
    grid.write_text('stop_time = 0.2\nstep = 0.02\nscene = "sod"\nparticles = [100, 140]\n'
                    'riemann_solver = ["llf", "hllc"]\n"probe[1].position" = [0.3, 0.7]\n')
    out = tmp_path / "cli.parquet"
    exe = Path(sys.executable).parent / "sphblast-sweep"
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "sphblast.cli"]
    env = {**_env(), "SPHBLAST_FMU": fmu}
    p = subprocess.run(cmd + [str(grid), "--scheduler", cluster.address, "--out", str(out)], env=env,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "8 cases, 8 ok, 0 failed" in p.stdout, p.stdout
    df = pd.read_parquet(out)
    cases = expand({"scene": "sod", "particles": [100, 140], "riemann_solver": ["llf", "hllc"],
                    "probe[1].position": [0.3, 0.7]})
    assert df[["scene", "particles", "riemann_solver", "probe[1].position"]].to_dict("records") == cases
    _assert_same_bits(df, _serial(fmu, cases), _outputs(fmu))
    # A bad value: exit status 2 and the parameter named.
    grid.write_text('scene = "sod"\nparticles = [1, 100]\n')
    p = subprocess.run(cmd + [str(grid), "--scheduler", cluster.address], env=env, capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 2 and "particles = 1" in p.stderr, (p.returncode, p.stderr)
    # A case the FMU refuses: exit status 1, the case and the FMU's message on stderr.
    grid.write_text('stop_time = 0.2\nstep = 0.02\nscene = "sod"\nparticles = 100\ngeometry = ["planar", "spherical"]\n')
    p = subprocess.run(cmd + [str(grid), "--scheduler", cluster.address, "--out", str(tmp_path / "f.parquet")], env=env,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 1 and "failed" in p.stderr and "planar" in p.stderr, (p.returncode, p.stderr)
    assert "2 cases, 1 ok, 1 failed" in p.stdout, p.stdout


# --- Findings of the audit: files collecting several sweeps, integer columns, checks made
# before anything runs, one-line errors of the console script. ---


class _Untouchable:
    """A `client` that must never be used: every check below happens before the sweep
    reaches for its client (sweep would raise TypeError on this object)."""


def test_a_file_collecting_several_sweeps_holds_defaults_both_ways_and_integers(fmu, cluster, tmp_path):
    out = tmp_path / "r.parquet"
    kw = dict(client=cluster.address, out=out, fmu=fmu, stop_time=STOP, step=STEP)
    first = sphblast.sweep({"scene": "sod", "particles": [100, 200]}, **kw)
    sphblast.sweep({"scene": "sod", "cfl": [0.3]}, **kw)
    with pytest.warns(UserWarning, match="1 of 1 cases failed"):
        bad = sphblast.sweep({"scene": "sod", "geometry": ["spherical"]}, **kw)  # refused by the FMU
    md = sphblast.model(fmu)
    saved = pd.read_parquet(out)
    assert len(saved) == 4 and saved["status"].tolist().count("error") == 1
    # Every parameter column is filled in every row: the FMU's default where a grid did not set it.
    for col in ("particles", "cfl", "geometry"):
        assert not saved[col].isna().any(), (col, saved[col].tolist())
    by_key = saved.set_index("case")
    assert by_key.loc[first["case"], "cfl"].tolist() == [md.default("cfl")] * 2
    assert by_key.loc[first["case"], "geometry"].tolist() == [md.default("geometry")] * 2
    cfl_row = saved[saved["cfl"] == 0.3]
    assert cfl_row["particles"].tolist() == [md.default("particles")]
    assert by_key.loc[bad["case"], "particles"].tolist() == [md.default("particles")]
    # Integer columns stay integers, nullable where the failed case has no value.
    ints = ["particles", "step_count", "particle_count", "clipped_pairs"]
    assert all(md.variables[n].type == "Integer" for n in ints)
    for frame in (saved, bad):
        for n in [n for n in ints if n in frame.columns]:  # the last grid does not set particles
            assert pd.api.types.is_integer_dtype(frame[n].dtype), (n, frame[n].dtype)
    assert str(bad["step_count"].dtype) == "Int64" and bad["step_count"].isna().all()
    csv = saved[["particles", "step_count"]].to_csv(index=False)
    assert ".0" not in csv, csv


def test_a_bad_grid_lists_every_problem_with_all_the_cases_it_affects(fmu):
    # Cases (grid order, from 0): (1, 0.5) (1, 2.0) (400, 0.5) (400, 2.0) (0, 0.5) (0, 2.0). The bad
    # cfl is in cases 1, 3 and 5, even though cases 1 and 5 also have a bad particle count.
    grid = {"particles": [1, 400, 0], "cfl": [0.5, 2.0]}
    with pytest.raises(sphblast.ParameterError) as e:
        sphblast.sweep(grid, client=_Untouchable(), fmu=fmu, stop_time=STOP, step=STEP)
    lines = str(e.value).splitlines()
    assert lines[0] == "bad grid, nothing run:", lines
    problems = {ln.strip().split(" is not accepted")[0]: ln.rsplit("(", 1)[1] for ln in lines[1:]}
    assert problems == {"particles = 1": "cases 0, 1)", "cfl = 2.0": "cases 1, 3, 5)",
                        "particles = 0": "cases 4, 5)"}, lines
    # All the numbers, however many, compactly: runs as a-b, progressions as a, b, ..., z.
    many = [{"particles": 1 if i % 7 == 0 else 100, "cfl": 2.0 if 10 <= i < 20 else 0.5} for i in range(30)]
    with pytest.raises(sphblast.ParameterError) as e:
        sphblast.sweep(many, client=_Untouchable(), fmu=fmu, stop_time=STOP, step=STEP)
    msg = str(e.value)
    assert "particles = 1 is not accepted" in msg and "(cases 0, 7, ..., 28)" in msg, msg
    assert "cfl = 2.0 is not accepted" in msg and "(cases 10-19)" in msg, msg
    with pytest.raises(sphblast.ParameterError, match=r"cfl = 2\.0 is not accepted.*\(case 1\)$"):
        sphblast.sweep({"particles": 100, "cfl": [0.5, 2.0]}, client=_Untouchable(), fmu=fmu,
                       stop_time=STOP, step=STEP)


def test_columns_whose_unit_depends_on_the_geometry_have_none(fmu):
    # docs/python.md: charge.mass (kg, kg/m or kg/m2), charge_energy and total_* have no single
    # unit, since one sweep column may hold cases of different geometries: attrs["units"] says None.
    units = sphblast.FmuTask.of(fmu, STOP, STEP).units()
    for c in ("charge.mass", "charge_energy", "total_mass", "total_momentum", "total_energy"):
        assert c in units and units[c] is None, (c, units.get(c))
    assert units["ambient.pressure"] == "Pa" and units["charge.radius"] == "m" and units["stop_time"] == "s"


def test_documented_special_values_are_checked_before_anything_runs(fmu, cluster):
    # charge.radius: > 0, or -1 (automatic); FMI's min/max cannot say so, the FMU documents it.
    md = sphblast.model(fmu)
    assert md.canonical("charge.radius", -1) == -1.0 and md.canonical("charge.radius", 0.05) == 0.05
    for bad in (0.0, -2.0):
        with pytest.raises(sphblast.ParameterError, match=rf"charge.radius = {bad!r} is not accepted.*\(0, inf\).*-1"):
            sphblast.simulate(fmu, stop_time=STOP, step=STEP, **{"charge.radius": bad})
    grid = {"scene": "free_air", "charge.model": "balloon", "charge.radius": [0.0, 0.05]}
    with pytest.raises(sphblast.ParameterError, match=r"(?s)nothing run.*charge.radius = 0.0"):
        sphblast.sweep(grid, client=cluster.address, fmu=fmu, stop_time=1e-5, step=1e-5)


def test_an_unusable_out_is_refused_before_anything_runs(fmu, tmp_path):
    out = tmp_path / "no-such-dir" / "x.parquet"
    with pytest.raises(FileNotFoundError, match=r"out = .*no-such-dir.*x\.parquet.*does not exist"):
        sphblast.sweep({"scene": "sod", "particles": [100]}, client=_Untouchable(), out=out, fmu=fmu,
                       stop_time=STOP, step=STEP)
    with pytest.raises(IsADirectoryError, match="is a directory"):
        sphblast.sweep({"scene": "sod", "particles": [100]}, client=_Untouchable(), out=tmp_path, fmu=fmu,
                       stop_time=STOP, step=STEP)
    not_parquet = tmp_path / "notes.parquet"
    not_parquet.write_text("not a parquet file")
    with pytest.raises(ValueError, match="notes.parquet.*is not a Parquet file"):
        sphblast.sweep({"scene": "sod", "particles": [100]}, client=_Untouchable(), out=not_parquet, fmu=fmu,
                       stop_time=STOP, step=STEP)
    if os.geteuid() != 0:  # root writes anywhere
        ro = tmp_path / "ro"
        ro.mkdir(mode=0o500)
        with pytest.raises(PermissionError, match="not writable"):
            sphblast.sweep({"scene": "sod", "particles": [100]}, client=_Untouchable(), out=ro / "x.parquet",
                           fmu=fmu, stop_time=STOP, step=STEP)


@pytest.mark.parametrize("grid, match", [
    ({"scene": "sod", "particles": []}, r"particles = \[\] is an empty list"),
    ([], "an empty list of cases"),
    ("scene=sod", "grid = 'scene=sod' is not accepted: a grid is a dict"),
    ([{"scene": "sod"}, "particles=100"], "case 1 = 'particles=100' is not accepted"),
    ({"particles": {200, 100}}, "a set has no order; give a list"),
])
def test_grids_that_mean_no_cases_or_are_no_grids_are_refused(fmu, grid, match):
    with pytest.raises(sphblast.ParameterError, match=match):
        sphblast.sweep(grid, client=_Untouchable(), fmu=fmu, stop_time=STOP, step=STEP)


def test_any_iterable_is_a_list_of_values_and_an_empty_grid_warns(fmu, cluster):
    assert expand({"scene": "sod", "particles": (n for n in (100, 200))}) == expand({"scene": "sod", "particles": [100, 200]})
    assert expand({"particles": np.array([100, 200]), "cfl": 0.3}) == [{"particles": 100, "cfl": 0.3},
                                                                      {"particles": 200, "cfl": 0.3}]
    with pytest.warns(UserWarning, match="sets no parameter"):
        df = sphblast.sweep({}, client=cluster.address, fmu=fmu, stop_time=1e-5, step=1e-5)
    assert len(df) == 1 and df["status"].tolist() == ["ok"]


def test_simulate_messages_and_an_unzipped_fmu_directory(fmu, cluster, tmp_path):
    with pytest.raises(sphblast.ParameterError, match=r"stop_time = 'abc' is not accepted.*\(0, inf\)"):
        sphblast.simulate(fmu, stop_time="abc")
    with pytest.raises(sphblast.ParameterError, match=r"step = 'x' is not accepted.*\(0, inf\)"):
        sphblast.simulate(fmu, stop_time=STOP, step="x")
    junk = tmp_path / "junk.fmu"
    junk.write_text("not a zip archive")
    with pytest.raises(sphblast.FmuError, match=r"junk\.fmu is not an FMU: not a zip archive"):
        sphblast.simulate(junk)
    with pytest.raises(sphblast.FmuError, match="without modelDescription.xml"):
        sphblast.simulate(tmp_path)
    # An unzipped FMU: accepted by simulate, model and sweep alike, the same bits as the .fmu.
    import zipfile

    d = tmp_path / "unzipped"
    with zipfile.ZipFile(fmu) as z:
        z.extractall(d)
    for p in (d / "binaries").rglob("*"):
        p.chmod(0o755)
    case = {"scene": "sod", "particles": 100}
    a = sphblast.simulate(d, stop_time=STOP, step=STEP, **case)
    b = sphblast.simulate(fmu, stop_time=STOP, step=STEP, **case)
    assert a.attrs["final"] == b.attrs["final"]
    assert sphblast.model(d).outputs == sphblast.model(fmu).outputs
    s = sphblast.sweep([case], client=cluster.address, fmu=d, stop_time=STOP, step=STEP)
    _assert_same_bits(s, _serial(fmu, [case]), _outputs(fmu))
    # The units of the model description ride along.
    assert b.attrs["units"]["probe[1].peak_pressure"] == sphblast.model(fmu).variables["probe[1].peak_pressure"].unit
    assert s.attrs["units"]["stop_time"] == "s"


def _cli(argv: list[str], capsys) -> tuple[int, str, str]:
    from sphblast import cli

    rc = cli.main(argv)
    o = capsys.readouterr()
    return rc, o.out, o.err


def test_console_script_bad_values_are_one_line_exit_2(fmu, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("SPHBLAST_FMU", fmu)
    g = tmp_path / "g.toml"
    for text, words in [('stop_time = "abc"\nscene = "sod"\n', ["stop_time = 'abc'", "(0, inf)"]),
                        ('stop_time = 0.2\nstep = 0.02\nscene = "sod"\nparticles = []\n', ["particles = []", "empty"]),
                        ("cases = 5\n", ["cases = 5"]),
                        ("particles = [\n", ["g.toml"])]:
        g.write_text(text)
        rc, out, err = _cli([str(g), "--scheduler", "tcp://127.0.0.1:1"], capsys)
        assert rc == 2 and len(err.strip().splitlines()) == 1, (text, rc, err)
        assert all(w in err for w in words), (text, err)
    g.write_text('stop_time = 0.2\nstep = 0.02\nscene = "sod"\nparticles = [100]\n')
    rc, out, err = _cli([str(g), "--out", str(tmp_path / "nonexist" / "x.parquet"), "--scheduler", "tcp://127.0.0.1:1"],
                        capsys)
    assert rc == 2 and "nonexist" in err and "does not exist" in err and len(err.strip().splitlines()) == 1, err
    junk = tmp_path / "junk.fmu"
    junk.write_text("no")
    rc, out, err = _cli([str(g), "--fmu", str(junk)], capsys)
    assert rc == 2 and "not an FMU" in err, err
    with pytest.raises(SystemExit):
        _cli(["--help"], capsys)
    text = capsys.readouterr().out
    assert "exit status" in text and "stdout" in text and "--connect-timeout" in text, text


def test_console_script_unreachable_scheduler_is_one_line(fmu, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("SPHBLAST_FMU", fmu)
    g = tmp_path / "g.toml"
    g.write_text('stop_time = 0.2\nstep = 0.02\nscene = "sod"\nparticles = [100]\n')
    t0 = time.monotonic()
    rc, out, err = _cli([str(g), "--scheduler", "tcp://127.0.0.1:1", "--connect-timeout", "1"], capsys)
    assert rc == 3 and "tcp://127.0.0.1:1" in err and len(err.strip().splitlines()) == 1, (rc, err)
    assert time.monotonic() - t0 < 15
    with pytest.raises(ConnectionError, match="tcp://127.0.0.1:1 not reachable within 1 s"):
        sphblast.sweep({"scene": "sod", "particles": [100]}, client="tcp://127.0.0.1:1", connect_timeout=1, fmu=fmu,
                       stop_time=STOP, step=STEP)


def test_a_failure_after_the_cases_started_is_a_sweep_aborted(cluster, fmu, tmp_path, monkeypatch, capsys):
    # A full disk while the results are written: not "nothing run" (exit 2) but a sweep that
    # stopped once started (exit 1), saying how far it got.
    import sphblast.sweeps as sw
    from sphblast import cli

    def full_disk(df, path):
        raise OSError("No space left on device")

    monkeypatch.setattr(sw, "_write", full_disk)
    out = tmp_path / "r.parquet"
    with pytest.raises(sphblast.SweepAborted, match=r"stopped after 1 of 1 cases: OSError: No space left on device"):
        sphblast.sweep({"scene": "sod", "particles": [60]}, client=cluster.address, out=out, fmu=fmu,
                       stop_time=STOP, step=STEP)
    g = tmp_path / "g.toml"
    g.write_text('scene = "sod"\nparticles = [60]\nstop_time = 0.2\nstep = 0.02\n')
    rc = cli.main([str(g), "--out", str(out), "--scheduler", cluster.address, "--fmu", str(fmu)])
    err = capsys.readouterr().err
    assert rc == 1 and "stopped after 1 of 1 cases" in err and len(err.strip().splitlines()) == 1, (rc, err)
