"""The SphBlast FMU through fmpy: finding it, its variables (read from modelDescription.xml),
checking parameter values against them, and one run on an FMU2Slave.

Nothing here hard-codes a value reference, a type, a range or an enumeration item: they all
come from the FMU's own model description.
"""

from __future__ import annotations

import ctypes
import hashlib
import math
import numbers
import os
import shutil
import tempfile
import threading
import warnings
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping, Sequence
from xml.etree import ElementTree

from fmpy import extract, read_model_description

ENV_FMU = "SPHBLAST_FMU"
FMU_RELPATH = Path("target") / "fmu" / "SphBlast.fmu"

if TYPE_CHECKING:
    import pandas as pd  # imported where used: a dask worker running cases never needs it


class ParameterError(ValueError):
    """A parameter name or value the FMU does not accept (the message names it and what is allowed).

    An error made by of() reports several problems: their messages are in `problems`."""

    @classmethod
    def of(cls, problems: Sequence[str]) -> "ParameterError":
        """Return one ParameterError reporting every message of `problems` (joined by "; ")."""
        e = cls("; ".join(problems))
        e.problems = list(problems)
        return e


class FmuError(RuntimeError):
    """An FMU call failed; the message carries the FMU's own error log lines."""


class FmuWarning(UserWarning):
    """The FMU logged a warning (status fmi2Warning): the run went on but may not measure what
    it seems to (a probe inside the charge, mode paper on a supersonic start, a coarse light
    side of a shock tube). Emitted through Python's `warnings` after the run."""


def check_fmu(path: str | os.PathLike[str], what: str = "FMU") -> Path:
    """Return `path` resolved if it is an FMU: a .fmu file (a zip archive holding
    modelDescription.xml) or an unzipped FMU directory (holding modelDescription.xml).
    Raises FileNotFoundError when nothing is there, FmuError when it is not an FMU."""
    p = Path(path)
    if p.is_dir():
        if not (p / "modelDescription.xml").is_file():
            raise FmuError(f"{what} {p} is a directory without modelDescription.xml: "
                           "give a .fmu file or an unzipped FMU directory")
        return p.resolve()
    if not p.is_file():
        raise FileNotFoundError(f"{what} {p} not found")
    if not zipfile.is_zipfile(p):
        raise FmuError(f"{what} {p} is not an FMU: not a zip archive (give a .fmu file or an unzipped FMU directory)")
    with zipfile.ZipFile(p) as z:
        if "modelDescription.xml" not in z.namelist():
            raise FmuError(f"{what} {p} is not an FMU: the archive holds no modelDescription.xml")
    return p.resolve()


def fmu_bytes(path: str | os.PathLike[str]) -> bytes:
    """Return the FMU at `path` as the bytes of a .fmu archive: the file's own bytes, or for
    an unzipped FMU directory a zip of its files (sorted, fixed timestamps: the same bytes
    for the same contents, so the unzipped cache of `unzipped` is shared)."""
    p = Path(path)
    if not p.is_dir():
        return p.read_bytes()
    import io

    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(x for x in p.rglob("*") if x.is_file()):
            info = zipfile.ZipInfo(f.relative_to(p).as_posix(), date_time=(1980, 1, 1, 0, 0, 0))
            info.external_attr = (f.stat().st_mode & 0o777) << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, f.read_bytes())
    return buf.getvalue()


def find_fmu(fmu: str | os.PathLike[str] | None = None) -> Path:
    """Return the path of the FMU to run: `fmu` if given, else $SPHBLAST_FMU, else
    target/fmu/SphBlast.fmu (what `cargo fmu` builds) in the first parent directory of the
    current directory (then of this package) that holds a Cargo.toml. `fmu` (or
    $SPHBLAST_FMU) may be a .fmu file or an unzipped FMU directory. Raises FileNotFoundError
    when it is not there, FmuError when it is not an FMU."""
    if fmu is None and os.environ.get(ENV_FMU):
        fmu = os.environ[ENV_FMU]
    if fmu is not None:
        return check_fmu(fmu)
    for start in (Path.cwd(), Path(__file__).resolve().parent):
        for d in (start, *start.parents):
            if (d / "Cargo.toml").is_file() and (d / FMU_RELPATH).is_file():
                return (d / FMU_RELPATH).resolve()
    raise FileNotFoundError(
        f"SphBlast.fmu not found: build it with `cargo fmu` in the repository ({FMU_RELPATH}) "
        f"or set {ENV_FMU} to its path")


@dataclass(frozen=True)
class Variable:
    """One scalar variable of the model description."""

    name: str
    vr: int
    type: str  # Real, Integer, Enumeration, Boolean, String
    causality: str
    variability: str
    start: Any
    min: float | None
    max: float | None
    items: dict[str, int] = field(default_factory=dict)  # Enumeration: item name -> value
    min_exclusive: bool = False  # min itself refused (x > min), from the FMU's vendor annotation
    gap: tuple[int, int] | None = None  # Integer values first..last refused inside [min, max] (vendor annotation)
    unit: str | None = None  # the variable's unit (or its declared type's), e.g. "Pa"; None if it has none
    special: tuple[float, ...] = ()  # values accepted outside [min, max] (e.g. -1 = automatic; see DOCUMENTED_DOMAINS)

    def allowed(self) -> str:
        """Return a human-readable statement of the values this variable accepts."""
        if self.type == "Enumeration":
            return "one of " + ", ".join(f"{k} ({v})" for k, v in self.items.items())
        if self.type in ("Real", "Integer"):
            fmt = (lambda x: str(int(x))) if self.type == "Integer" else (lambda x: f"{x:g}")
            lo = "-inf" if self.min is None else fmt(self.min)
            hi = "inf" if self.max is None else fmt(self.max)
            left = "(" if self.min is None or self.min_exclusive else "["
            right = ")" if self.max is None else "]"
            if self.gap is not None:  # e.g. particles: -1 (the scene's default) or [2, 10000000]
                below = ", ".join(str(k) for k in range(int(self.min), self.gap[0])) if self.min is not None else ""
                return f"an integer: {below} or in [{self.gap[1] + 1}, {hi}{right}"
            text = f"{'a real' if self.type == 'Real' else 'an integer'} in {left}{lo}, {hi}{right}"
            if self.special:
                text += ", or " + " or ".join(fmt(x) for x in self.special) + " (automatic)"
            return text
        return "a bool" if self.type == "Boolean" else "a string"


def _num(x: Any) -> float | None:
    return None if x is None else float(x)


VENDOR_TOOL = "sphblast"

# Domains that the FMU documents in a variable's description but that neither FMI 2.0's
# min/max nor its vendor annotation can state: name -> (exclusive lower bound, special values
# accepted besides). charge.radius: "> 0; -1 = automatic" (the FMU refuses anything else at
# initialisation, whatever the charge model). Applied only to a Real variable for which the FMU
# gives no min of its own.
DOCUMENTED_DOMAINS: dict[str, tuple[float, tuple[float, ...]]] = {"charge.radius": (0.0, (-1.0,))}


def _bounds(path: str | os.PathLike[str]) -> tuple[dict[str, float], dict[str, tuple[int, int]]]:
    """What FMI 2.0's min and max cannot say, from the FMU's
    <VendorAnnotations><Tool name="sphblast"><Bounds>: the Real variables whose min is itself
    refused (<ExclusiveMin name=.. value=../>; FMI 2.0's min is inclusive) and the Integers that
    refuse first..last inside [min, max] (<Gap name=.. first=.. last=../>); ({}, {}) for an FMU
    without them (Sdof.fmu)."""
    p = Path(path)
    if p.is_dir():
        text = (p / "modelDescription.xml").read_bytes()
    else:
        with zipfile.ZipFile(p) as z:
            text = z.read("modelDescription.xml")
    bounds = f"VendorAnnotations/Tool[@name='{VENDOR_TOOL}']/Bounds"
    root = ElementTree.fromstring(text)
    exclusive = {e.get("name", ""): float(e.get("value", "nan")) for e in root.iterfind(f"{bounds}/ExclusiveMin")}
    gaps = {e.get("name", ""): (int(e.get("first", "0")), int(e.get("last", "-1"))) for e in root.iterfind(f"{bounds}/Gap")}
    return exclusive, gaps


class Model:
    """The variables of one FMU (read once from its modelDescription.xml)."""

    def __init__(self, path: str | os.PathLike[str]):
        try:
            md = read_model_description(str(path))
        except (zipfile.BadZipFile, KeyError, ElementTree.ParseError, IsADirectoryError, NotADirectoryError) as e:
            raise FmuError(f"{path} is not an FMU ({type(e).__name__}: {e}): give a .fmu file or an unzipped "
                           "FMU directory") from None
        self.path = str(path)
        self.description = md
        self.guid: str = md.guid
        self.identifier: str = md.coSimulation.modelIdentifier
        self.variable_step: bool = bool(md.coSimulation.canHandleVariableCommunicationStepSize)
        de = md.defaultExperiment
        self.start_time: float = float(de.startTime) if de is not None and de.startTime is not None else 0.0
        self.stop_time: float | None = float(de.stopTime) if de is not None and de.stopTime is not None else None
        self.step: float | None = float(de.stepSize) if de is not None and de.stepSize is not None else None
        self.variables: dict[str, Variable] = {}
        exclusive, gaps = _bounds(path)
        for v in md.modelVariables:
            items = {}
            if v.type == "Enumeration":
                items = {it.name: int(it.value) for it in v.declaredType.items}
            lo = v.min if v.min is not None else getattr(v.declaredType, "min", None)
            hi = v.max if v.max is not None else getattr(v.declaredType, "max", None)
            unit = v.unit if v.unit else getattr(v.declaredType, "unit", None) or None
            min_exclusive = v.name in exclusive and _num(lo) == exclusive[v.name]
            special: tuple[float, ...] = ()
            if v.name in DOCUMENTED_DOMAINS and v.type == "Real" and lo is None:
                lo, special = DOCUMENTED_DOMAINS[v.name]
                min_exclusive = True
            self.variables[v.name] = Variable(v.name, int(v.valueReference), v.type, v.causality, v.variability,
                                              v.start, _num(lo), _num(hi), items,
                                              min_exclusive=min_exclusive,
                                              gap=gaps.get(v.name) if v.type == "Integer" else None,
                                              unit=unit, special=special)
        self.parameters = [n for n, v in self.variables.items()
                           if v.causality in ("parameter", "input") and v.variability != "constant"]
        self.outputs = [n for n, v in self.variables.items() if v.causality == "output"]

    def units(self, names: Any = None) -> dict[str, str | None]:
        """Return {name: unit} of the variables `names` (default: every variable) as the model
        description gives them ("Pa", "s", "Pa.s", ...; None where it gives none, e.g. counts and
        the variables whose unit depends on the geometry: charge.mass, charge_energy, total_*)."""
        names = self.variables if names is None else names
        return {n: self.variables[n].unit for n in names if n in self.variables}

    def canonical(self, name: str, value: Any) -> Any:
        """Return `value` checked and in canonical form for parameter `name`: the item name for
        an Enumeration (given as name or integer), int, float, bool or str otherwise.
        Raises ParameterError naming the parameter and the allowed range or items."""
        v = self.variables.get(name)
        if v is None or name not in self.parameters:
            what = "an output, not a parameter" if v is not None else "not a variable of the FMU"
            raise ParameterError(f"{name!r} is {what}; settable: {', '.join(self.parameters)}")
        bad = ParameterError(f"{name} = {value!r} is not accepted: {name} takes {v.allowed()}")
        if v.type == "Enumeration":
            if isinstance(value, str) and value in v.items:
                return value
            if isinstance(value, numbers.Integral) and not isinstance(value, bool):
                for k, i in v.items.items():
                    if i == int(value):
                        return k
            raise bad
        if v.type == "Boolean":
            if isinstance(value, bool):
                return value
            raise bad
        if v.type == "String":
            if isinstance(value, str):
                return value
            raise bad
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise bad
        if v.type == "Integer":
            if isinstance(value, numbers.Integral):
                x: int | float = int(value)
            elif math.isfinite(float(value)) and float(value).is_integer():
                x = int(value)
            else:
                raise bad
        else:
            x = float(value)
            if not math.isfinite(x):
                raise bad
            if x in v.special:
                return x
        if (v.min is not None and (x < v.min or (v.min_exclusive and x == v.min))) or (v.max is not None and x > v.max):
            raise bad
        if v.gap is not None and v.gap[0] <= x <= v.gap[1]:
            raise bad
        return x

    def default(self, name: str) -> Any:
        """Return the canonical start value of parameter `name` (the FMU's default)."""
        v = self.variables[name]
        if v.type == "Enumeration":
            return next(k for k, i in v.items.items() if i == int(v.start))
        conv = {"Real": float, "Integer": int, "Boolean": lambda s: str(s).lower() in ("true", "1"), "String": str}
        return conv[v.type](v.start)

    def experiment(self, stop_time: float | None, step: float | None) -> tuple[float, float]:
        """Return (stop_time, step): the given ones, else the DefaultExperiment's (step: else
        1/500 of the run). Raises ParameterError on a non-positive or non-finite value."""
        stop = self.stop_time if stop_time is None else stop_time
        if stop is None:
            raise ParameterError("stop_time: the FMU has no DefaultExperiment stopTime; give one")
        if isinstance(stop, bool) or not isinstance(stop, numbers.Real) or not math.isfinite(float(stop)) \
                or float(stop) <= self.start_time:
            raise ParameterError(f"stop_time = {stop!r} is not accepted: stop_time takes a real in "
                                 f"({self.start_time:g}, inf) (after the start time)")
        stop = float(stop)
        h = step if step is not None else (self.step if self.step is not None else (stop - self.start_time) / 500)
        if isinstance(h, bool) or not isinstance(h, numbers.Real) or not math.isfinite(float(h)) or float(h) <= 0:
            raise ParameterError(f"step = {h!r} is not accepted: step takes a real in (0, inf)")
        return stop, float(h)


# Caches: one parsed model per FMU file and process; one unzipped directory per FMU content and
# machine (under the temporary directory, named by the FMU's sha256, shared by the processes of a
# sweep and reused by the next one), so that a sweep extracts the FMU at most once per worker.
_LOCK = threading.Lock()
_MODELS: dict[tuple[str, int, int], Model] = {}
_UNZIPPED: dict[str, str] = {}  # sha256 of the FMU -> unzipped directory


def model(path: str | os.PathLike[str]) -> Model:
    """Return the (cached) Model of the FMU (or unzipped FMU directory) at `path`."""
    st = os.stat(path)
    key = (os.path.realpath(path), st.st_mtime_ns, st.st_size)
    with _LOCK:
        if key not in _MODELS:
            _MODELS[key] = Model(path)
        return _MODELS[key]


def unzipped(data: bytes, sha: str | None = None) -> str:
    """Return the directory holding the FMU with contents `data` unzipped:
    <tmp>/sphblast-fmu-<uid>/<sha256>, extracted by the first process that needs it (into a
    temporary sibling, then renamed, so that a concurrent process never sees half of it)."""
    sha = sha or hashlib.sha256(data).hexdigest()
    with _LOCK:
        d = _UNZIPPED.get(sha)
        if d is not None and os.path.isfile(os.path.join(d, "modelDescription.xml")):
            return d
        root = Path(tempfile.gettempdir()) / f"sphblast-fmu-{os.getuid() if hasattr(os, 'getuid') else 'user'}"
        root.mkdir(mode=0o700, exist_ok=True)
        d = str(root / sha)
        if not os.path.isfile(os.path.join(d, "modelDescription.xml")):
            tmp = tempfile.mkdtemp(dir=root, prefix=f".{sha[:8]}-")
            try:
                f = Path(tmp) / "model.fmu"
                f.write_bytes(data)
                extract(str(f), unzipdir=os.path.join(tmp, "x"))
                try:
                    os.rename(os.path.join(tmp, "x"), d)
                except OSError:  # another process was first
                    if not os.path.isfile(os.path.join(d, "modelDescription.xml")):
                        raise
            finally:
                shutil.rmtree(tmp, ignore_errors=True)
        _UNZIPPED[sha] = d
        return d


def run(mdl: Model, unzipdir: str, parameters: Mapping[str, Any], stop_time: float, step: float,
        record: bool = True, instance: str = "sphblast") -> tuple[list[float], list[list[Any]]]:
    """Run one FMU2Slave instance from the unzipped FMU: set the (canonical) parameters, step on
    the grid start + n * step up to stop_time (the last step cut to stop_time, as fmpy's
    simulate_fmu does), read every output. Returns (times, rows): rows[i] holds the outputs in
    `mdl.outputs` order at times[i]; with record=False only the final point.
    Raises FmuError with the FMU's error log when an FMU call fails."""
    from fmpy import calloc, free
    from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy

    log: list[str] = []
    warned: list[str] = []

    def logger(env: Any, name: Any, status: int, category: Any, message: Any) -> None:
        if status >= 2:  # discard, error, fatal
            log.append(message.decode(errors="replace"))
        elif status == 1:  # warning: told once the run is over
            warned.append(message.decode(errors="replace"))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(ctypes.byref(cb))

    by_type: dict[str, tuple[list[int], list[Any]]] = {}
    for name, value in parameters.items():
        v = mdl.variables[name]
        x = v.items[value] if v.type == "Enumeration" else value
        t = "Integer" if v.type == "Enumeration" else v.type
        by_type.setdefault(t, ([], []))[0].append(v.vr)
        by_type[t][1].append(x)
    outs = [mdl.variables[n] for n in mdl.outputs]
    groups = {t: [i for i, v in enumerate(outs) if (v.type if v.type != "Enumeration" else "Integer") == t]
              for t in ("Real", "Integer", "Boolean", "String")}
    groups = {t: ix for t, ix in groups.items() if ix}
    vrs = {t: [outs[i].vr for i in ix] for t, ix in groups.items()}

    slave = FMU2Slave(guid=mdl.guid, unzipDirectory=unzipdir, modelIdentifier=mdl.identifier, instanceName=instance)
    times: list[float] = []
    rows: list[list[Any]] = []

    def sample(t: float) -> None:
        row: list[Any] = [None] * len(outs)
        for ty, ix in groups.items():
            vals = getattr(slave, f"get{ty}")(vrs[ty])
            for i, x in zip(ix, vals):
                row[i] = x
        times.append(t)
        rows.append(row)

    instantiated = False
    try:
        slave.instantiate(callbacks=cb, loggingOn=False)
        instantiated = True
        t0 = mdl.start_time
        slave.setupExperiment(startTime=t0, stopTime=stop_time)
        for ty, (r, x) in by_type.items():
            getattr(slave, f"set{ty}")(r, x)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        if record:
            sample(t0)
        t, n = t0, 0
        while not (t > stop_time or math.isclose(t, stop_time)):
            nxt = t0 + (n + 1) * step
            if nxt > stop_time and not math.isclose(nxt, stop_time):
                if not mdl.variable_step:
                    break
                nxt = stop_time
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=nxt - t)
            t, n = nxt, n + 1
            if record:
                sample(t)
        if not record:
            sample(t)
        slave.terminate()
    except Exception as e:
        msg = f"{type(e).__name__}: {e}"
        if log:
            msg += " | FMU log: " + " | ".join(log[-5:])
        raise FmuError(msg) from None
    finally:
        if instantiated:
            slave.freeInstance()
        else:
            slave.freeLibrary()
    for w in warned:
        warnings.warn(w, FmuWarning, stacklevel=2)
    return times, rows


def simulate(fmu: str | os.PathLike[str] | None = None, stop_time: float | None = None, step: float | None = None,
             **parameters: Any) -> pd.DataFrame:
    """Run the FMU once with the given parameters (FMU variable names: pass dotted or indexed
    names as `**{"charge.mass": 2.0}`; Enumerations by item name or integer).

    fmu: a .fmu file or an unzipped FMU directory (default: see find_fmu).

    Returns a DataFrame indexed by time (the communication points start + n * step up to
    stop_time; default: the FMU's DefaultExperiment), one column per output. Its attrs hold
    "final" (dict: every output at stop_time, e.g. probe[k].peak_pressure, .impulse,
    .arrival_time), "parameters" (the canonical parameters), "stop_time", "step" and "units"
    ({column: unit} from the model description, None where it gives none). Pressures
    (probe[k].pressure, .peak_pressure, wall_pressure, wall_peak_pressure) are absolute:
    subtract ambient.pressure for the overpressure; impulses are of the overpressure.
    Raises ParameterError for a bad name or value (before running), FmuError if the FMU fails
    or `fmu` is not an FMU."""
    import pandas as pd

    path = find_fmu(fmu)
    mdl = model(path)
    params = {k: mdl.canonical(k, v) for k, v in parameters.items()}
    stop, h = mdl.experiment(stop_time, step)
    unzipdir = str(path) if path.is_dir() else unzipped(path.read_bytes())
    times, rows = run(mdl, unzipdir, params, stop, h, record=True)
    df = pd.DataFrame(rows, columns=mdl.outputs, index=pd.Index(times, name="time"))
    df.attrs.update(final=dict(zip(mdl.outputs, rows[-1])), parameters=params, stop_time=stop, step=h,
                    units={"time": "s", **mdl.units(mdl.outputs)})
    return df
