"""sphblast-sweep GRID.toml [--scheduler ADDRESS] [--out results.parquet] [--fmu PATH]

GRID.toml: parameter = [values] (a scalar is one value; a dotted name is a TOML dotted key,
charge.mass = [0.5, 1.0]; quote a name with brackets, "probe[1].position" = [1.0, 2.0]),
optional stop_time and step; or, instead of the lists, an array of tables [[cases]], one per
case. An empty list of values is refused (it would mean no cases).
"""

from __future__ import annotations

import argparse
import os
import sys
import tomllib
import warnings
from typing import Any, Mapping, Sequence

from .fmu import FmuError, ParameterError
from .sweeps import CONNECT_TIMEOUT, Grid, SweepAborted, failed, sweep

EPILOG = f"""output:
  without --out the results table goes to stdout as CSV (one row per case); with --out it is
  written to the Parquet file and stdout gets a one-line summary. Failed cases are listed on
  stderr either way.

exit status:
  0  every case ran ok
  1  some case failed (each printed on stderr with its message; the others are in the results),
     or the sweep stopped after its cases had started (a lost scheduler, a full disk; with --out
     the results so far are in the file and a rerun resumes)
  2  nothing run: a bad grid, TOML file, option, FMU or --out path (one message on stderr)
  3  nothing run: the dask scheduler of --scheduler was not reachable within --connect-timeout
     seconds (default {CONNECT_TIMEOUT:g})
"""


def _flatten(d: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        if isinstance(v, Mapping):
            out.update(_flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def read_grid(path: str) -> tuple[Grid, float | None, float | None]:
    """Return (grid, stop_time, step) read from the TOML file at `path`."""
    with open(path, "rb") as f:
        doc = tomllib.load(f)
    stop, step = doc.pop("stop_time", None), doc.pop("step", None)
    if "cases" in doc:
        cases = doc.pop("cases")
        if doc:
            raise ParameterError(f"{path}: give either [[cases]] or parameter lists, not both ({', '.join(doc)})")
        if not isinstance(cases, list) or not all(isinstance(c, Mapping) for c in cases):
            raise ParameterError(f"{path}: cases = {cases!r} is not accepted: give [[cases]] tables, one per case")
        return [_flatten(c) for c in cases], stop, step
    return _flatten(doc), stop, step


def main(argv: Sequence[str] | None = None) -> int:
    """Run the sweep of a TOML grid; print a summary (or the table without --out).
    Returns the exit status: 0 all cases ok, 1 some failed or the sweep stopped once started, 2 nothing run for a bad grid,
    TOML value, option, FMU or --out path, 3 the scheduler was not reachable (see EPILOG)."""
    ap = argparse.ArgumentParser(prog="sphblast-sweep", description=__doc__, epilog=EPILOG,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("grid", help="TOML file of parameter lists")
    ap.add_argument("--scheduler", help="dask scheduler address (tcp://host:8786); default: a local cluster")
    ap.add_argument("--out", help="Parquet file of the results (resumed when it exists; its directory must exist); "
                                  "default: CSV on stdout")
    ap.add_argument("--connect-timeout", type=float, default=CONNECT_TIMEOUT, metavar="SECONDS",
                    help=f"how long to wait for the --scheduler (default {CONNECT_TIMEOUT:g})")
    ap.add_argument("--fmu", help="the FMU (default: $SPHBLAST_FMU or target/fmu/SphBlast.fmu of the repository)")
    a = ap.parse_args(argv)
    if not (a.connect_timeout > 0 and a.connect_timeout != float("inf")):
        ap.error(f"--connect-timeout = {a.connect_timeout:g} is not accepted: it takes seconds in (0, inf)")
    try:
        grid, stop, step = read_grid(a.grid)
        if isinstance(grid, Mapping) and not grid:
            print(f"sphblast-sweep: note: {a.grid} sets no parameter: one case with every parameter at the "
                  "FMU's default", file=sys.stderr)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            df = sweep(grid, client=a.scheduler, out=a.out, fmu=a.fmu, stop_time=stop, step=step,
                       connect_timeout=a.connect_timeout)
    except SweepAborted as e:
        print(f"sphblast-sweep: {e}", file=sys.stderr)
        return 1
    except ConnectionError as e:  # before OSError: it is one
        print(f"sphblast-sweep: {e}", file=sys.stderr)
        return 3
    except tomllib.TOMLDecodeError as e:
        print(f"sphblast-sweep: {a.grid}: {e}", file=sys.stderr)
        return 2
    except (ParameterError, FmuError, OSError, ValueError) as e:
        print(f"sphblast-sweep: {e}", file=sys.stderr)
        return 2
    bad = failed(df)
    for _, r in bad.iterrows():
        print(f"sphblast-sweep: case {r['case']} failed: {r['error']}", file=sys.stderr)
    try:
        if a.out:
            print(f"{len(df)} cases, {len(df) - len(bad)} ok, {len(bad)} failed -> {a.out}")
        else:
            df.to_csv(sys.stdout, index=False)
        sys.stdout.flush()
    except BrokenPipeError:
        # The reader went away (`sphblast-sweep grid.toml | head`): the results are in --out
        # or were not wanted; no traceback, and no second error when Python flushes at exit.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 1 if len(bad) else 0


if __name__ == "__main__":
    sys.exit(main())
