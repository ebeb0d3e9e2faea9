"""Parameter sweeps on dask.distributed: one FMU instance per case, results in grid order,
Parquet output written atomically after every batch of finished cases, resume from it.

What a case runs is a *task* (see `Task`): `FmuTask` runs the SphBlast FMU; a task chaining
two FMUs (e.g. blast -> single-degree-of-freedom structure, for a P-I diagram) implements the
same three methods and names its FMUs in `fmus`, which the sweep ships to every worker once.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import numbers
import os
import sys
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable, Mapping, Protocol, Sequence

from . import fmu as _fmu

if TYPE_CHECKING:
    import pandas as pd  # imported where used: a dask worker running cases never needs it

Grid = Mapping[str, Any] | Sequence[Mapping[str, Any]]
KEY = "case"
STATUS = "status"
ERROR = "error"


class Task(Protocol):
    """What one case of a sweep runs. It is pickled to the workers, so keep it small."""

    fmus: Mapping[str, str]  # role -> path of an FMU the task needs; shipped to the workers once

    def validate(self, case: Mapping[str, Any]) -> dict[str, Any]:
        """Return the case's parameters in canonical form, every parameter the sweep may set
        filled in; raise fmu.ParameterError naming a bad parameter and what it accepts (with
        several bad parameters, preferably fmu.ParameterError.of(messages), one per problem:
        sweep lists each problem with every case it affects)."""
        ...

    def defaults(self, names: Iterable[str]) -> dict[str, Any]:
        """Return the canonical default value of each parameter in `names`."""
        ...

    def key(self, case: Mapping[str, Any]) -> str:
        """Return a stable key of a canonical case: equal keys <=> the same run."""
        ...

    def settings(self) -> dict[str, Any]:
        """Return the settings common to every case (a column each in the frame)."""
        ...

    def columns(self) -> list[str]:
        """Return the names of the results run() returns."""
        ...

    def run(self, case: Mapping[str, Any], dirs: Mapping[str, str]) -> dict[str, Any]:
        """Run a canonical case with the FMUs unzipped in dirs[role]; return its scalar results."""
        ...

    # Optional (a task without them still works): integer_columns() -> the parameters and
    # results that are integers (kept as int64 in the frame, as pandas' nullable Int64 when a
    # failed case leaves them empty, whatever the values); units() -> {column: unit or None},
    # stored in the frame's attrs["units"].


@dataclass(frozen=True)
class FmuTask:
    """One run of one FMU per case; the results are every output at stop_time."""

    fmu: str
    stop_time: float
    step: float

    @classmethod
    def of(cls, fmu: str | os.PathLike[str] | None = None, stop_time: float | None = None,
           step: float | None = None) -> "FmuTask":
        """Return the task for the FMU `fmu` (see fmu.find_fmu) with the run's stop_time and
        step (default: the FMU's DefaultExperiment)."""
        path = _fmu.find_fmu(fmu)
        stop, h = _fmu.model(path).experiment(stop_time, step)
        return cls(str(path), stop, h)

    @property
    def fmus(self) -> dict[str, str]:
        return {"fmu": self.fmu}

    def validate(self, case: Mapping[str, Any]) -> dict[str, Any]:
        """Check every parameter of the case, not only up to the first bad one: the
        ParameterError raised lists each problem (one per bad parameter, also in its
        `problems` attribute), so that sweep can attribute each to all its cases."""
        mdl = _fmu.model(self.fmu)
        out: dict[str, Any] = {}
        problems: list[str] = []
        for k, v in case.items():
            try:
                out[k] = mdl.canonical(k, v)
            except _fmu.ParameterError as e:
                problems.append(str(e))
        if problems:
            raise _fmu.ParameterError.of(problems)
        return out

    def defaults(self, names: Iterable[str]) -> dict[str, Any]:
        mdl = _fmu.model(self.fmu)
        return {k: mdl.default(k) for k in names}

    def settings(self) -> dict[str, Any]:
        return {"stop_time": self.stop_time, "step": self.step}

    def key(self, case: Mapping[str, Any]) -> str:
        mdl = _fmu.model(self.fmu)
        # Parameters at their default do not change the run: leave them out of the key.
        set_ = {k: v for k, v in case.items() if v != mdl.default(k)}
        blob = json.dumps([sorted(set_.items()), self.stop_time, self.step], default=str)
        return hashlib.sha256(blob.encode()).hexdigest()[:16]

    def columns(self) -> list[str]:
        """Return the names of the results run() returns (the FMU's outputs)."""
        return list(_fmu.model(self.fmu).outputs)

    def integer_columns(self) -> list[str]:
        """Return the Integer parameters and outputs of the FMU."""
        return [n for n, v in _fmu.model(self.fmu).variables.items() if v.type == "Integer"]

    def units(self) -> dict[str, str | None]:
        """Return {column: unit} of the settings, parameters and outputs (None: no unit given)."""
        mdl = _fmu.model(self.fmu)
        return {"stop_time": "s", "step": "s", **mdl.units(mdl.parameters), **mdl.units(mdl.outputs)}

    def run(self, case: Mapping[str, Any], dirs: Mapping[str, str]) -> dict[str, Any]:
        d = dirs["fmu"]
        mdl = _fmu.model(d)
        _, rows = _fmu.run(mdl, d, case, self.stop_time, self.step, record=False)
        return dict(zip(mdl.outputs, rows[-1]))


def _values(name: str, v: Any) -> list[Any]:
    """Return the values of grid entry `name`: a string, a number or any other non-iterable is
    one value; a list, tuple, range, array, generator or other iterable is its values in order.
    Raises ParameterError for a set (it has no order, so the cases would have none)."""
    if isinstance(v, (str, bytes, Mapping)) or getattr(v, "ndim", None) == 0:  # a numpy scalar is one value
        return [v]
    if isinstance(v, (set, frozenset)):
        raise _fmu.ParameterError(f"{name} = {v!r} is not accepted: a set has no order; give a list "
                                  f"(e.g. sorted(...))")
    if isinstance(v, Iterable):
        return list(v)
    return [v]


def _cases_of(grid: Any) -> list[Any]:
    """Return the cases of a list grid; raise ParameterError if `grid` is not a grid at all."""
    if isinstance(grid, (str, bytes)) or not isinstance(grid, Iterable):
        raise _fmu.ParameterError(f"grid = {grid!r} is not accepted: a grid is a dict of value lists "
                                  "({'particles': [100, 200]}) or a list of dicts, one per case")
    cases = list(grid)
    for i, c in enumerate(cases):
        if not isinstance(c, Mapping):
            raise _fmu.ParameterError(f"case {i} = {c!r} is not accepted: a list grid holds one dict of "
                                      "parameter values per case")
    return cases


def _case_numbers(ix: Sequence[int]) -> str:
    """Return every case number of the increasing `ix`, compactly: "case 3", "cases 1, 3, 5",
    a run of 3 or more consecutive numbers as "4-9", an arithmetic progression of 4 or more
    with a step above 1 as "1, 3, ..., 11" (its first two and last terms)."""
    parts: list[str] = []
    i, n = 0, len(ix)
    while i < n:
        j = i + 1
        if j < n:
            d = ix[j] - ix[i]
            while j + 1 < n and ix[j + 1] - ix[j] == d:
                j += 1
            length = j - i + 1
            if d == 1 and length >= 3:
                parts.append(f"{ix[i]}-{ix[j]}")
                i = j + 1
                continue
            if d > 1 and length >= 4:
                parts.append(f"{ix[i]}, {ix[i + 1]}, ..., {ix[j]}")
                i = j + 1
                continue
        parts.append(str(ix[i]))
        i += 1
    return ("case " if n == 1 else "cases ") + ", ".join(parts)


def expand(grid: Grid) -> list[dict[str, Any]]:
    """Return the cases of `grid`: a dict of value lists -> their cartesian product (the last
    key varying fastest; a scalar is a one-value list; any non-string iterable, e.g. a tuple,
    range, array or generator, is a list of values; a set is refused, it has no order), or a
    list of dicts -> the dicts. Raises ParameterError when `grid` is neither."""
    if isinstance(grid, Mapping):
        keys = list(grid)
        lists = [_values(k, v) for k, v in grid.items()]
        return [dict(zip(keys, combo)) for combo in itertools.product(*lists)]
    return [dict(c) for c in _cases_of(grid)]


def _execute(task: Task, blobs: Mapping[str, tuple[str, bytes]], case: Mapping[str, Any]) -> dict[str, Any]:
    """Worker side: run one case. Returns the task's results with status "ok", or status
    "error" and the message (an FMU failure is a result of the case, not a task failure)."""
    dirs = {role: _fmu.unzipped(data, sha) for role, (sha, data) in blobs.items()}
    try:
        return {**task.run(case, dirs), STATUS: "ok", ERROR: None}
    except Exception as e:  # noqa: BLE001 -- reported in the frame, by case
        return {STATUS: "error", ERROR: f"{type(e).__name__}: {e}"}


def _write(df: pd.DataFrame, out: Path) -> None:
    """Write `df` to Parquet at `out` atomically: a temporary file beside it, fsync, rename."""
    tmp = out.with_name(f".{out.name}.{os.getpid()}.tmp")
    with open(tmp, "wb") as f:
        df.to_parquet(f, index=False, engine="pyarrow")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, out)


# Dask's diagnostics that cost CPU while the FMU runs: the statistical profiler samples the
# running task's stack every 10 ms, the system monitor polls psutil every 0.5 s, the event loop
# ticks every 20 ms. Together about 4 % of a core per idle worker process, 1 % with these.
QUIET_WORKERS = {"distributed.worker.profile.enabled": False,
                 "distributed.admin.system-monitor.interval": "2s",
                 "distributed.admin.tick.interval": "200ms"}


def local_cluster(n_workers: int | None = None) -> tuple[Any, list[Any]]:
    """Return (Client, [client, cluster]) of a LocalCluster of `n_workers` (default: one per
    core) single-threaded worker processes with dask's profiler off (QUIET_WORKERS)."""
    import dask
    from dask.distributed import Client, LocalCluster

    with dask.config.set(QUIET_WORKERS):
        cluster = LocalCluster(n_workers=n_workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=":0")
        c = Client(cluster)
    return c, [c, cluster]


# How long sweep waits for a scheduler given by address (dask's own default is 30 s).
CONNECT_TIMEOUT = 10.0


def _client(client: Any, connect_timeout: float | None = None) -> tuple[Any, list[Any]]:
    """Return (dask Client, things to close afterwards) for `client` (see sweep). Raises
    ConnectionError naming the address when a scheduler address cannot be reached within
    `connect_timeout` seconds (default CONNECT_TIMEOUT)."""
    from dask.distributed import Client

    if isinstance(client, Client):
        return client, []
    if isinstance(client, str):
        t = CONNECT_TIMEOUT if connect_timeout is None else connect_timeout
        try:
            c = Client(client, timeout=t)
        except (OSError, TimeoutError, ValueError) as e:
            raise ConnectionError(f"dask scheduler {client} not reachable within {t:g} s "
                                  f"({type(e).__name__}: {e})") from None
        return c, [c]
    if client is not None:
        raise TypeError(f"client must be a dask.distributed.Client, an address string or None, not {client!r}")
    return local_cluster()


def _show_progress() -> bool:
    return sys.stderr.isatty() and "PYTEST_CURRENT_TEST" not in os.environ


def _missing(v: Any) -> bool:
    """Whether a frame cell holds no value (None, NaN, pandas.NA)."""
    import pandas as pd

    return v is None or v is pd.NA or (isinstance(v, float) and math.isnan(v))


def _column(values: list[Any], integer: bool) -> Any:
    """Return the values of one frame column as a pandas array: integers (all the present
    values ints, or `integer` and all of them integral) as int64, or as nullable Int64 when
    some are missing (a failed case); anything else as pandas infers it."""
    import pandas as pd

    present = [v for v in values if not _missing(v)]
    ints = bool(present) and all(isinstance(v, numbers.Integral) and not isinstance(v, bool) for v in present)
    if not ints and integer:
        ints = all(isinstance(v, numbers.Real) and not isinstance(v, bool) and float(v).is_integer() for v in present)
    if ints:
        if len(present) == len(values):
            return pd.array([int(v) for v in values], dtype="int64")
        return pd.array([None if _missing(v) else int(v) for v in values], dtype="Int64")
    return pd.Series(values, dtype=object if not present else None).array


def _check_out(out: str | os.PathLike[str]) -> Path:
    """Return Path(out) if a Parquet file can be written there (its directory exists);
    raise FileNotFoundError / IsADirectoryError naming `out` otherwise."""
    p = Path(out)
    if p.is_dir():
        raise IsADirectoryError(f"out = {str(out)!r} is a directory: give the path of a Parquet file")
    if not p.parent.is_dir():
        raise FileNotFoundError(f"out = {str(out)!r}: the directory {str(p.parent)!r} does not exist")
    return p


def _writable(out: Path, given: str | os.PathLike[str]) -> None:
    """Raise PermissionError naming `given` when the directory of `out` is not writable (the
    results are written to a temporary file beside it, then renamed)."""
    if not os.access(out.parent, os.W_OK | os.X_OK):
        raise PermissionError(f"out = {str(given)!r}: the directory {str(out.parent)!r} is not writable")


def _read_old(out: Path, given: str | os.PathLike[str]) -> pd.DataFrame:
    import pandas as pd

    try:
        old = pd.read_parquet(out)
    except Exception as e:  # noqa: BLE001 -- pyarrow raises several kinds
        raise ValueError(f"out = {str(given)!r} is not a Parquet file of a sweep ({type(e).__name__}: {e})") from None
    lack = [c for c in (KEY, STATUS) if c not in old.columns]
    if lack:
        raise ValueError(f"out = {str(given)!r} is not the file of a sweep: it has no {', '.join(lack)} column")
    return old


def sweep(grid: Grid, client: Any = None, out: str | os.PathLike[str] | None = None,
          fmu: str | os.PathLike[str] | None = None, stop_time: float | None = None, step: float | None = None,
          task: Task | None = None, progress: bool | None = None,
          connect_timeout: float | None = None) -> pd.DataFrame:
    """Run every case of `grid` (see expand) in its own FMU instance on dask.

    grid: a dict of value lists (their cartesian product; a scalar is one value) or a list of
    dicts (one per case). An empty list of values, or an empty list of cases, is refused (it
    means no cases); {} is one case with every parameter at the FMU's default (warned about).
    client: a dask.distributed.Client, a scheduler address ("tcp://host:8786"), or None for a
    LocalCluster with one single-threaded worker process per core (closed afterwards).
    connect_timeout: seconds to wait for a scheduler given by address (default
    CONNECT_TIMEOUT, 10 s); ConnectionError naming the address after that.
    out: a Parquet file; cases already in it with status "ok" are not rerun (matched by key),
    and it is rewritten atomically after every batch of finished cases. Rows of other grids
    in it are kept, each parameter column filled with the FMU's default where a grid did not
    set it. Its directory must exist and be writable (checked before anything runs).
    fmu, stop_time, step: the run (default: fmu.find_fmu() and the DefaultExperiment);
    task: instead of them, what a case runs (see Task), e.g. a chain of two FMUs.
    progress: show a tqdm progress bar on stderr; None (default): only when stderr is a
    terminal and not under pytest.

    Returns one row per case in grid order: "case" (the stable key), every parameter of the
    grid (unset ones at the FMU's default), stop_time and step, every result (the outputs at
    stop_time), "status" ("ok" or "error") and "error" (the message of a failed case, which is
    also warned about). Integer parameters and results are int64 (nullable Int64 when a
    failed case leaves them empty). attrs["units"]: {column: unit} (None: no unit given).
    Raises fmu.ParameterError for a bad grid, FileNotFoundError / PermissionError for an
    unusable `out`, ConnectionError for an unreachable scheduler, all before submitting
    anything."""
    import pandas as pd

    if task is None:
        task = FmuTask.of(fmu, stop_time, step)
    elif fmu is not None or stop_time is not None or step is not None:
        raise TypeError("give either task or fmu/stop_time/step")
    if isinstance(grid, Mapping):
        grid = {k: _values(k, v) for k, v in grid.items()}
        empty = [k for k, v in grid.items() if not v]
        if empty:
            raise _fmu.ParameterError(f"bad grid, nothing run: {empty[0]} = [] is an empty list of values, "
                                      "which means no cases; give at least one value")
        if not grid:
            warnings.warn("the grid sets no parameter: one case with every parameter at the FMU's default",
                          stacklevel=2)
    else:
        grid = _cases_of(grid)
        if not grid:
            raise _fmu.ParameterError("bad grid, nothing run: an empty list of cases; give at least one case")
    raw = expand(grid)
    names = list(dict.fromkeys(k for c in raw for k in c))
    # Every problem of every case: a case with two bad parameters counts under both.
    errors: dict[str, list[int]] = {}
    cases: list[dict[str, Any]] = []
    for i, c in enumerate(raw):
        try:
            cases.append(task.validate(c))
        except _fmu.ParameterError as e:
            for m in getattr(e, "problems", None) or [str(e)]:
                errors.setdefault(m, []).append(i)
    if errors:
        lines = [f"{m} ({_case_numbers(ix)})" for m, ix in errors.items()]
        raise _fmu.ParameterError("bad grid, nothing run:\n  " + "\n  ".join(lines))
    defaults = task.defaults(names)
    cases = [{**defaults, **c} for c in cases]
    keys = [task.key(c) for c in cases]
    extra = task.settings()
    result_cols = task.columns()
    int_cols = set(task.integer_columns()) if hasattr(task, "integer_columns") else set()
    units = dict(task.units()) if hasattr(task, "units") else {}

    out_path = _check_out(out) if out is not None else None
    old = _read_old(out_path, out) if out_path is not None and out_path.exists() else None
    done: dict[str, dict[str, Any]] = {}
    if old is not None:
        for rec in old[old[STATUS] == "ok"].to_dict("records"):
            done[rec[KEY]] = rec
    todo = list(dict.fromkeys(k for k in keys if k not in done))
    results: dict[str, dict[str, Any]] = dict(done)
    case_of = dict(zip(keys, cases))

    def frame(only_finished: bool) -> pd.DataFrame:
        rows = []
        for k, c in zip(keys, cases):
            if k in results:
                r = results[k]
                rows.append({KEY: k, **c, **extra, **{n: r.get(n) for n in result_cols},
                             STATUS: r[STATUS], ERROR: r.get(ERROR)})
            elif not only_finished:
                raise RuntimeError(f"case {k} has no result")
        df = _tidy(rows, int_cols)
        df.attrs["units"] = {c: units.get(c) for c in df.columns if c in units}
        return df

    # The rows of the file that belong to other grids, filled once (see save()).
    earlier: dict[str, Any] = {}

    def save() -> None:
        if out_path is None:
            return
        cur = frame(only_finished=True)
        if old is not None:
            if not earlier:
                # One file, several grids: every parameter column holds a value in every row,
                # the FMU's default where a grid did not set it (both ways: the older rows get
                # this grid's new parameters, this grid's rows the older ones'). The older rows
                # and the defaults do not change during the sweep: computed at the first save.
                rest = old[~old[KEY].isin(set(keys))]
                fill = {k: defaults[k] for k in names}
                known = set(cur.columns) | set(extra) | set(result_cols)
                for k in [c for c in rest.columns if c not in known]:
                    try:
                        fill[k] = task.defaults([k])[k]
                    except Exception:  # noqa: BLE001 -- not a parameter of this task: left as it is
                        pass
                records = rest.to_dict("records")
                for r in records:
                    for k, d in fill.items():
                        if _missing(r.get(k)):
                            r[k] = d
                earlier.update(records=records, fill=fill, columns=list(rest.columns))
            if earlier["records"]:
                mine = cur.to_dict("records")
                for r in mine:
                    for k, d in earlier["fill"].items():
                        if _missing(r.get(k)):
                            r[k] = d
                cur = _tidy(earlier["records"] + mine, int_cols,
                            order=list(dict.fromkeys([*earlier["columns"], *cur.columns])))
        _write(cur, out_path)

    if todo:
        from dask.distributed import as_completed
        from tqdm import tqdm

        if out_path is not None:
            _writable(out_path, out)
        c, to_close = _client(client, connect_timeout)
        started = False
        try:
            blobs = {}
            for role, path in task.fmus.items():
                data = _fmu.fmu_bytes(path)
                blobs[role] = (hashlib.sha256(data).hexdigest(), data)
            # A fresh key per sweep (hash=False): a content-hashed key, released by the previous
            # sweep while this one scatters it again, would drop the data and cancel the cases.
            [blob_future] = c.scatter([blobs], broadcast=True, hash=False)
            tag = os.urandom(4).hex()
            started = True
            futures = {c.submit(_execute, task, blob_future, case_of[k], key=f"sphblast-{k}-{tag}"): k for k in todo}
            show = _show_progress() if progress is None else progress
            bar = tqdm(total=len(todo), unit="case", disable=not show)
            with bar:
                for batch in as_completed(futures, with_results=True, raise_errors=False).batches():
                    for fut, res in batch:
                        # A result that arrived is kept whatever the future's status became
                        # since: a worker killed after its result was fetched makes the key
                        # "lost", and the result stays valid.
                        if not isinstance(res, dict):
                            # No result: the worker died too often (KilledWorker), a lost
                            # dependency, cancelled, ...
                            exc = res[1] if isinstance(res, tuple) and len(res) == 3 else res
                            res = {STATUS: "error", ERROR: f"{type(exc).__name__}: {exc} (dask: {fut.status})"}
                        results[futures[fut]] = res
                    bar.update(len(batch))
                    save()
        except Exception as e:
            if not started:
                raise
            kept = f"; the {len(results)} results so far are in {out_path}" if out_path is not None else ""
            raise SweepAborted(f"the sweep stopped after {len(results)} of {len(keys)} cases: "
                               f"{type(e).__name__}: {e}{kept}") from e
        finally:
            for x in to_close:
                x.close()
    df = frame(only_finished=False)
    failed = df[df[STATUS] != "ok"]
    if len(failed):
        warnings.warn(f"{len(failed)} of {len(df)} cases failed; first: {failed[ERROR].iloc[0]}", stacklevel=2)
    return df


class SweepAborted(RuntimeError):
    """A sweep that stopped after its cases had started (a lost scheduler, a full disk):
    unlike the errors raised before anything runs, some cases may have run; with `out` their
    results are in the file, and a rerun resumes from it."""


def _tidy(rows: Sequence[Mapping[str, Any]], integer: Iterable[str] = (),
          order: Sequence[str] | None = None) -> pd.DataFrame:
    """Return the frame of `rows` (dicts; a missing key is a missing value) with its columns
    in `order` (default: first appearance), status and error last; integer columns (all the
    present values ints, or named in `integer`) as int64, or pandas' nullable Int64 where a
    failed case left them empty, instead of float64."""
    import pandas as pd

    cols = list(order) if order is not None else list(dict.fromkeys(k for r in rows for k in r))
    for c in (STATUS, ERROR):
        if c not in cols:
            cols.append(c)
    cols = [c for c in cols if c not in (STATUS, ERROR)] + [STATUS, ERROR]
    ints = set(integer)
    return pd.DataFrame({c: _column([r.get(c) for r in rows], c in ints) for c in cols}, columns=cols,
                        index=pd.RangeIndex(len(rows)))


def failed(df: pd.DataFrame) -> pd.DataFrame:
    """Return the rows of a sweep frame whose case failed (status != "ok")."""
    return df[df[STATUS] != "ok"]


__all__: Iterable[str] = ["sweep", "expand", "FmuTask", "Task", "failed"]
