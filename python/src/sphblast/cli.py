"""sphblast-sweep GRID.toml [--scheduler ADDRESS] [--out results.parquet] [--fmu PATH]

GRID.toml: parameter = [values] (a scalar is one value; a dotted name is a TOML dotted key,
charge.mass = [0.5, 1.0]; quote a name with brackets, "probe[1].position" = [1.0, 2.0]),
optional stop_time and step; or, instead of the lists, an array of tables [[cases]], one per
case.
"""

from __future__ import annotations

import argparse
import os
import sys
import tomllib
import warnings
from typing import Any, Mapping, Sequence

from .fmu import ParameterError
from .sweeps import Grid, failed, sweep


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
        return [_flatten(c) for c in cases], stop, step
    return _flatten(doc), stop, step


def main(argv: Sequence[str] | None = None) -> int:
    """Run the sweep of a TOML grid; print a summary (or the table without --out).
    Returns the exit status: 0 all cases ok, 1 some failed, 2 a bad grid."""
    ap = argparse.ArgumentParser(prog="sphblast-sweep", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("grid", help="TOML file of parameter lists")
    ap.add_argument("--scheduler", help="dask scheduler address (tcp://host:8786); default: a local cluster")
    ap.add_argument("--out", help="Parquet file of the results (resumed when it exists)")
    ap.add_argument("--fmu", help="the FMU (default: $SPHBLAST_FMU or target/fmu/SphBlast.fmu of the repository)")
    a = ap.parse_args(argv)
    try:
        grid, stop, step = read_grid(a.grid)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            df = sweep(grid, client=a.scheduler, out=a.out, fmu=a.fmu, stop_time=stop, step=step)
    except (ParameterError, FileNotFoundError, tomllib.TOMLDecodeError) as e:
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
