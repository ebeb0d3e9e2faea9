"""Pressure-impulse (P-I) diagrams of an elastic-perfectly-plastic SDOF structure (Sdof.fmu)
loaded by the reflected blast on a rigid wall computed by SphBlast.

The load. For each scaled standoff Z (m/kg^(1/3)) ONE run of the SphBlast command line,
`sphblast run --scene free_air --charge-mass 1 --wall-standoff Z --wall-csv FILE`, gives the
reflected pressure history p(t) on a rigid wall at Z m from 1 kg of TNT. Hopkinson-Cranz
(cube-root) scaling turns it into the history of any charge W at the standoff R = Z W^(1/3):
the same pressures at the times t W^(1/3) (so the impulse is i_1kg W^(1/3) and the peak is
unchanged). That is what makes the sweep over charge mass cheap: a bisection on W needs only
the SDOF runs, never another blast run. The coupling is one-way: the wall is rigid, the
structure's motion does not change the load.

By default (pi_diagram) the load is idealised first: an instantaneous rise
(WallLoad.sharp_front: the smeared numerical rise, scaled by W^(1/3), would otherwise load a
structure gradually at large W) and the positive phase only (WallLoad.positive_phase).

The structure. Sdof.fmu (see docs/sdof.md) gets the overpressure as a piecewise-constant
input (one FMI step per interval of the history, the interval's mean pressure by trapezoids,
so the impulse is kept; the FMU integrates exactly for a constant load), then one step of
free vibration; the answer is the output `ductility` = max |x| / x_e, x_e = R_u / K.

The asymptotes (undamped, elastic-perfectly-plastic, any pulse shape; from energy balance):

* impulsive (duration << natural period): the impulse I = i A gives the mass the kinetic
  energy (i A)^2 / (2 M), all of it absorbed as strain energy by the peak:
  mu >= 1: (i A)^2 / (2 M) = R_u x_e (mu - 1/2)  ->  i = sqrt(2 M R_u x_e (mu - 1/2)) / A
  mu <= 1: (i A)^2 / (2 M) = K (mu x_e)^2 / 2      ->  i = mu x_e sqrt(K M) / A
* quasi-static (duration >> natural period, a suddenly applied constant load): the work of
  the constant force F = P A up to the peak equals the strain energy:
  mu >= 1: P A mu x_e = R_u x_e (mu - 1/2)  ->  P = R_u (1 - 1/(2 mu)) / A
  mu <= 1: P A mu x_e = K (mu x_e)^2 / 2     ->  P = mu R_u / (2 A)

i is the impulse per unit area (Pa s) and P the pressure (Pa); A converts them to the force
on the structure (I = i A, F = P A), hence the division by A.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import numbers
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable, Mapping, Sequence

from . import fmu as _fmu
from . import sweeps as _sweeps

if TYPE_CHECKING:
    import pandas as pd

ENV_SDOF = "SDOF_FMU"
ENV_CLI = "SPHBLAST_CLI"
SDOF_RELPATH = Path("target") / "fmu" / "Sdof.fmu"
CLI_RELPATH = Path("target") / "release" / "sphblast"
STRUCTURE_KEYS = ("mass", "stiffness", "yield_resistance", "area")


def _in_repo(rel: Path) -> Path | None:
    for start in (Path.cwd(), Path(__file__).resolve().parent):
        for d in (start, *start.parents):
            if (d / "Cargo.toml").is_file() and (d / rel).is_file():
                return (d / rel).resolve()
    return None


def find_sdof(fmu: str | os.PathLike[str] | None = None) -> Path:
    """Return the Sdof FMU: `fmu`, else $SDOF_FMU, else target/fmu/Sdof.fmu of the
    repository (what `cargo fmu` builds). Raises FileNotFoundError."""
    fmu = fmu if fmu is not None else os.environ.get(ENV_SDOF) or None
    if fmu is not None:
        return _fmu.check_fmu(fmu, "Sdof FMU")  # a .fmu file or an unzipped FMU directory
    p = _in_repo(SDOF_RELPATH)
    if p is None:
        raise FileNotFoundError(f"Sdof.fmu not found: build it with `cargo fmu` ({SDOF_RELPATH}) or set {ENV_SDOF}")
    return p


def find_cli(cli: str | os.PathLike[str] | None = None) -> Path:
    """Return the sphblast command line: `cli`, else $SPHBLAST_CLI, else target/release/sphblast
    of the repository (`cargo build --release`), else `sphblast` on PATH. Raises FileNotFoundError."""
    cli = cli if cli is not None else os.environ.get(ENV_CLI) or None
    if cli is not None:
        if not Path(cli).is_file():
            raise FileNotFoundError(f"sphblast command line {cli} not found")
        return Path(cli).resolve()
    p = _in_repo(CLI_RELPATH) or (Path(w) if (w := shutil.which("sphblast")) else None)
    if p is None:
        raise FileNotFoundError(f"the sphblast command line was not found: `cargo build --release` ({CLI_RELPATH}) "
                                f"or set {ENV_CLI}")
    return p


def _positive(name: str, x: Any) -> float:
    if isinstance(x, bool) or not isinstance(x, numbers.Real) or not math.isfinite(x) or x <= 0:
        raise ValueError(f"{name} = {x!r}: must be a finite number > 0")
    return float(x)


def _values(name: str, x: Any) -> list[Any]:
    """Return `x` as a list of values, as a sweep's grid entry is read (`sweeps._values`: a
    number is one value, any non-string iterable its values), but a string is refused."""
    if isinstance(x, (str, bytes)):
        raise ValueError(f"{name} = {x!r}: give a number or a list of numbers")
    return _sweeps._values(name, x)


def _bisection_settings(w_range: Any, rtol: Any, max_segments: Any) -> tuple[tuple[float, float], float, int]:
    """Return (w_range, rtol, max_segments) checked: 0 < low < high, rtol > 0, max_segments an
    integer >= 1; raise ValueError naming the bad one and what it takes."""
    try:
        lo, hi = w_range
    except (TypeError, ValueError):
        raise ValueError(f"w_range = {w_range!r}: give (low, high) charge masses in kg, 0 < low < high") from None
    lo, hi = _positive("w_range low", lo), _positive("w_range high", hi)
    if not lo < hi:
        raise ValueError(f"w_range = {w_range!r}: needs low < high (charge masses in kg, 0 < low < high)")
    rtol = _positive("rtol", rtol)
    if isinstance(max_segments, bool) or not isinstance(max_segments, numbers.Integral) or max_segments < 1:
        raise ValueError(f"max_segments = {max_segments!r}: must be an integer >= 1")
    return (lo, hi), rtol, int(max_segments)


def _sdof_parameters(mdl: Any, structure: Mapping[str, Any]) -> dict[str, Any]:
    """Return the Sdof parameters of `structure` checked against the FMU (ParameterError
    naming a bad one); ambient_pressure is refused: the load given to the FMU is an
    overpressure, so it stays at 0."""
    if "ambient_pressure" in structure:
        raise ValueError(f"structure: ambient_pressure = {structure['ambient_pressure']!r} is not accepted: "
                         "ambient_pressure is set here (the load is an overpressure, ambient_pressure stays 0); "
                         "leave it out")
    return {k: mdl.canonical(k, v) for k, v in structure.items()}


def _structure(s: Mapping[str, Any]) -> tuple[float, float, float, float]:
    missing = [k for k in STRUCTURE_KEYS if k not in s]
    if missing:
        raise ValueError(f"structure lacks {', '.join(missing)} (needs {', '.join(STRUCTURE_KEYS)})")
    return tuple(_positive(k, s[k]) for k in STRUCTURE_KEYS)  # type: ignore[return-value]


def impulsive_asymptote(mu: float, structure: Mapping[str, Any]) -> float:
    """Return the impulse per unit area i (Pa s) of a very short pulse that gives ductility
    `mu` (undamped EPP SDOF; mass, stiffness, yield_resistance, area from `structure`):
    i = sqrt(2 M R_u x_e (mu - 1/2)) / A for mu >= 1, mu x_e sqrt(K M) / A below."""
    mu = _positive("mu", mu)
    m, k, ru, a = _structure(structure)
    xe = ru / k
    if mu >= 1:
        return math.sqrt(2 * m * ru * xe * (mu - 0.5)) / a
    return mu * xe * math.sqrt(k * m) / a


def quasi_static_asymptote(mu: float, structure: Mapping[str, Any]) -> float:
    """Return the pressure P (Pa) of a suddenly applied, very long constant load that gives
    ductility `mu`: P = R_u (1 - 1/(2 mu)) / A for mu >= 1, mu R_u / (2 A) below."""
    mu = _positive("mu", mu)
    _, _, ru, a = _structure(structure)
    if mu >= 1:
        return ru * (1 - 1 / (2 * mu)) / a
    return mu * ru / (2 * a)


def natural_period(structure: Mapping[str, Any]) -> float:
    """Return 2 pi sqrt(M / K), s."""
    m, k, _, _ = _structure(structure)
    return 2 * math.pi * math.sqrt(m / k)


@dataclass(frozen=True)
class WallLoad:
    """The reflected overpressure history q(t) (Pa, over the ambient) on a rigid wall at the
    scaled standoff z (m/kg^(1/3)) from 1 kg of TNT; `scaled(w)` gives it for w kg."""

    z: float
    t: tuple[float, ...]
    q: tuple[float, ...]

    def __post_init__(self) -> None:
        if len(self.t) != len(self.q) or len(self.t) < 2:
            raise ValueError("a wall load needs t and q of the same length >= 2")
        if any(b <= a for a, b in zip(self.t, self.t[1:])):
            raise ValueError("the times of a wall load must increase")

    @property
    def peak(self) -> float:
        """Peak reflected overpressure, Pa (the same for every charge at this z)."""
        return max(self.q)

    @property
    def impulse(self) -> float:
        """Positive-phase reflected impulse of 1 kg, Pa s (trapezoids from the first positive
        overpressure until it first falls below zero after the peak)."""
        t, q = self.t, self.q
        k = max(range(len(q)), key=q.__getitem__)
        i0 = next(i for i in range(len(q)) if q[i] > 0)
        total = 0.0
        for i in range(max(i0 - 1, 0), len(q) - 1):
            a, b = max(q[i], 0.0), q[i + 1]
            if i + 1 > k and b < 0:
                break
            total += 0.5 * (a + max(b, 0.0)) * (t[i + 1] - t[i])
        return total

    def sharp_front(self) -> "WallLoad":
        """Return the load with an instantaneous rise: the samples between the arrival (the
        first overpressure above 1e-3 of the peak) and the peak dropped, the rest moved back
        by that rise time. The numerical shock of a coarse run rises over a few substeps; the
        rise time scales with W^(1/3) like the rest, and a rise comparable to the natural
        period would load the structure gradually (a dynamic load factor 1, not 2) and miss
        the quasi-static asymptote of a suddenly applied load."""
        t, q = self.t, self.q
        k = max(range(len(q)), key=q.__getitem__)
        ia = next(i for i in range(len(q)) if q[i] > 1e-3 * q[k])
        if ia == k or ia == 0:
            return self
        shift = t[k] - t[ia]
        eps = 1e-6 * min([shift] + [t[j + 1] - t[j] for j in range(k, min(k + 1, len(t) - 1))])
        nt = list(t[:ia]) + [t[ia], t[ia] + eps] + [x - shift for x in t[k + 1:]]
        nq = list(q[:ia]) + [0.0, q[k]] + list(q[k + 1:])
        return WallLoad(self.z, tuple(nt), tuple(nq))

    def positive_phase(self) -> "WallLoad":
        """Return the load cut at the end of its positive phase (the first zero crossing after
        the peak, interpolated), zero afterwards: the negative phase dropped, as in the
        design P-I diagrams (it can drive the rebound past the inbound peak)."""
        t, q = self.t, self.q
        k = max(range(len(q)), key=q.__getitem__)
        e = next((j for j in range(k + 1, len(q)) if q[j] < 0), None)
        if e is None:
            return self
        tc = t[e - 1] + (t[e] - t[e - 1]) * q[e - 1] / (q[e - 1] - q[e])
        nt, nq = list(t[:e]), list(q[:e])
        if tc > nt[-1]:
            nt.append(tc)
            nq.append(0.0)
        else:
            nq[-1] = 0.0
        return WallLoad(self.z, tuple(nt), tuple(nq))

    def scaled(self, w: float) -> tuple[list[float], list[float]]:
        """Hopkinson-Cranz: the history of w kg at the standoff z w^(1/3): (t w^(1/3), q)."""
        s = _positive("charge mass", w) ** (1 / 3)
        return [x * s for x in self.t], list(self.q)


def wall_load(z: float, particles: int = 10, cli: str | os.PathLike[str] | None = None,
              ambient_pressure: float = 101325.0, args: Sequence[str] = ()) -> WallLoad:
    """Run the SphBlast command line once for 1 kg of TNT and a rigid wall at z m (so z is
    the scaled standoff in m/kg^(1/3)) with `particles` per charge radius and return the
    wall's overpressure history. `args`: more `sphblast run` options."""
    z = _positive("z", z)
    if isinstance(particles, bool) or not isinstance(particles, int) or particles < 2:
        raise ValueError(f"particles = {particles!r}: must be an integer >= 2")
    exe = find_cli(cli)
    with tempfile.TemporaryDirectory(prefix="sphblast-pi-") as d:
        f = Path(d) / "wall.csv"
        cmd = [str(exe), "run", "--scene", "free_air", "--charge-mass", "1", "--wall-standoff", repr(z),
               "--particles", str(particles), "--ambient-pressure", repr(float(ambient_pressure)),
               "--wall-csv", str(f), *args]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"sphblast run failed (exit {r.returncode}): {r.stderr.strip()}")
        with open(f, newline="") as fh:
            rows = list(csv.reader(fh))
    if rows[0] != ["t", "p"]:
        raise RuntimeError(f"unexpected wall CSV header {rows[0]}")
    t = tuple(float(a) for a, _ in rows[1:])
    q = tuple(float(b) - ambient_pressure for _, b in rows[1:])
    return WallLoad(z, t, q)


def _segments(t: Sequence[float], q: Sequence[float], max_segments: int) -> tuple[list[float], list[float]]:
    """Return (durations, pressures) of the piecewise-constant load with the trapezoid
    impulse of (t, q) over each interval: one segment up to the sample before the first
    non-zero pressure (the quiet time before arrival), then the history's own intervals, or
    when there are more than max_segments of them, uniform bins of its cumulative impulse
    from that sample on. The impulse is kept either way."""
    n = len(t) - 1
    cum = [0.0]
    for i in range(n):
        cum.append(cum[-1] + 0.5 * (q[i] + q[i + 1]) * (t[i + 1] - t[i]))
    top = max(abs(x) for x in q)
    ia = next((i for i in range(len(q)) if abs(q[i]) > 1e-9 * top), 0)
    s = max(ia - 1, 0)
    dts: list[float] = []
    ps: list[float] = []
    if s > 0:
        dts.append(t[s] - t[0])
        ps.append((cum[s] - cum[0]) / dts[0])
    if n - s <= max_segments:
        dts += [t[i + 1] - t[i] for i in range(s, n)]
        ps += [(cum[i + 1] - cum[i]) / (t[i + 1] - t[i]) for i in range(s, n)]
        return dts, ps
    import numpy as np

    grid = np.linspace(t[s], t[-1], max_segments + 1)
    c = np.interp(grid, t, cum)
    dt = np.diff(grid)
    return dts + dt.tolist(), ps + (np.diff(c) / dt).tolist()


def sdof_ductility(t: Sequence[float], q: Sequence[float], structure: Mapping[str, Any],
                   fmu: str | os.PathLike[str] | None = None, tail: float | None = None,
                   max_segments: int = 2000, unzipdir: str | None = None) -> float:
    """Return the Sdof FMU's `ductility` (max |x| / x_e) under the overpressure history (t, q)
    (s, Pa; piecewise constant, see _segments) followed by `tail` seconds of free vibration
    (default: 2 natural periods). `structure`: Sdof parameters (mass, stiffness,
    yield_resistance, area, optionally damping, damping_ratio)."""
    _structure(structure)
    path = str(find_sdof(fmu)) if unzipdir is None else unzipdir
    mdl = _fmu.model(path)
    params = _sdof_parameters(mdl, structure)
    if unzipdir is None:
        unzipdir = path if Path(path).is_dir() else _fmu.unzipped(Path(path).read_bytes())
    dts, ps = _segments(t, q, max_segments)
    tail = 2 * natural_period(structure) if tail is None else _positive("tail", tail)
    dts.append(tail)
    ps.append(0.0)
    return _run_sdof(mdl, unzipdir, params, dts, ps)


def _run_sdof(mdl: Any, unzipdir: str, params: Mapping[str, Any], dts: Sequence[float], ps: Sequence[float]) -> float:
    from fmpy.fmi2 import FMU2Slave

    v = mdl.variables
    slave = FMU2Slave(guid=mdl.guid, unzipDirectory=unzipdir, modelIdentifier=mdl.identifier, instanceName="sdof")
    slave.instantiate(loggingOn=False)
    try:
        stop = sum(dts)
        slave.setupExperiment(startTime=0.0, stopTime=stop)
        slave.setReal([v[k].vr for k in params], [float(x) for x in params.values()])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        vr_p = [v["pressure"].vr]
        t = 0.0
        for h, p in zip(dts, ps):
            slave.setReal(vr_p, [p])
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
        mu = slave.getReal([v["ductility"].vr])[0]
        slave.terminate()
    finally:
        slave.freeInstance()
    return float(mu)


def charge_for_ductility(load: WallLoad, mu: float, structure: Mapping[str, Any],
                         fmu: str | os.PathLike[str] | None = None, w_range: tuple[float, float] = (1e-6, 1e6),
                         rtol: float = 1e-3, unzipdir: str | None = None, max_segments: int = 2000) -> dict[str, Any]:
    """Find by bisection (on log W) the charge W (kg) whose Hopkinson-Cranz-scaled wall load
    (`load` at its z) gives the ductility `mu`. The ductility grows with W at a fixed z (the
    same pressures, a longer pulse). Returns {"charge_mass", "ductility" (reached at it),
    "impulse" (positive phase, Pa s), "peak_pressure" (Pa), "evaluations", "bracketed"};
    when `mu` is out of reach in w_range (e.g. the peak pressure is below the quasi-static
    asymptote) charge_mass and impulse are NaN and bracketed False. Stops when the bracket
    is within rtol (relative) in W."""
    mu = _positive("mu", mu)
    (lo, hi), rtol, max_segments = _bisection_settings(w_range, rtol, max_segments)
    if unzipdir is None:
        path = find_sdof(fmu)
        unzipdir = str(path) if path.is_dir() else _fmu.unzipped(path.read_bytes())

    def duct(w: float) -> float:
        t, q = load.scaled(w)
        return sdof_ductility(t, q, structure, tail=None, max_segments=max_segments, unzipdir=unzipdir)

    out = {"z": load.z, "mu": mu, "peak_pressure": load.peak}
    f_lo, f_hi = duct(lo), duct(hi)
    n = 2
    if not f_lo <= mu <= f_hi:
        return {**out, "charge_mass": math.nan, "ductility": math.nan, "impulse": math.nan, "evaluations": n,
                "bracketed": False}
    while hi / lo > 1 + rtol:
        mid = math.sqrt(lo * hi)
        f = duct(mid)
        n += 1
        if f < mu:
            lo = mid
        else:
            hi = mid
    w = math.sqrt(lo * hi)
    return {**out, "charge_mass": w, "ductility": duct(w), "impulse": load.impulse * w ** (1 / 3),
            "evaluations": n + 1, "bracketed": True}


@dataclass(frozen=True)
class PiTask:
    """A sweep task (see sweeps.Task): one case = (z, mu), run = the bisection on the charge
    mass with the Sdof FMU and the 1 kg wall load of that z (computed beforehand, carried in
    the task: a few thousand numbers per z)."""

    sdof: str
    structure: tuple[tuple[str, float], ...]
    loads: tuple[WallLoad, ...]
    w_range: tuple[float, float]
    rtol: float
    max_segments: int

    @property
    def fmus(self) -> dict[str, str]:
        return {"sdof": self.sdof}

    def _load(self, z: float) -> WallLoad:
        for ld in self.loads:
            if ld.z == z:
                return ld
        raise _fmu.ParameterError(f"z = {z!r}: no wall load computed for it (have {[ld.z for ld in self.loads]})")

    def validate(self, case: Mapping[str, Any]) -> dict[str, Any]:
        if set(case) != {"z", "mu"}:
            raise _fmu.ParameterError(f"a P-I case is {{z, mu}}, got {sorted(case)}")
        problems = []
        try:
            self._load(case["z"])
        except _fmu.ParameterError as e:
            problems.append(str(e))
        try:
            mu = _positive("mu", case["mu"])
        except ValueError as e:
            problems.append(str(e))
        if problems:  # both, when both are bad: sweep lists each problem with all its cases
            raise _fmu.ParameterError.of(problems)
        return {"z": float(case["z"]), "mu": mu}

    def defaults(self, names: Iterable[str]) -> dict[str, Any]:
        return {}

    def key(self, case: Mapping[str, Any]) -> str:
        ld = self._load(case["z"])
        blob = json.dumps([case["z"], case["mu"], self.structure, self.w_range, self.rtol, self.max_segments,
                           hashlib.sha256(repr((ld.t, ld.q)).encode()).hexdigest()])
        return hashlib.sha256(blob.encode()).hexdigest()[:16]

    def settings(self) -> dict[str, Any]:
        return {}

    def columns(self) -> list[str]:
        return ["charge_mass", "ductility", "impulse", "peak_pressure", "evaluations", "bracketed"]

    def integer_columns(self) -> list[str]:
        return ["evaluations"]

    def units(self) -> dict[str, str | None]:
        return dict(PI_UNITS)

    def run(self, case: Mapping[str, Any], dirs: Mapping[str, str]) -> dict[str, Any]:
        r = charge_for_ductility(self._load(case["z"]), case["mu"], dict(self.structure), w_range=self.w_range,
                                 rtol=self.rtol, unzipdir=dirs["sdof"], max_segments=self.max_segments)
        return {k: r[k] for k in self.columns()}


# The columns of a pi_diagram frame and their units (attrs["units"] of the frame).
PI_UNITS: dict[str, str | None] = {"z": "m/kg^(1/3)", "mu": None, "charge_mass": "kg", "standoff": "m",
                                   "impulse": "Pa.s", "peak_pressure": "Pa", "ductility": None,
                                   "evaluations": None, "bracketed": None}
PI_COLUMNS = ["z", "mu", "charge_mass", "standoff", "impulse", "peak_pressure", "ductility", "evaluations",
              "bracketed", "status", "error"]


def pi_diagram(z: Sequence[float] | float, mu: Sequence[float] | float, structure: Mapping[str, Any], *,
               particles: int = 10, sdof_fmu: str | os.PathLike[str] | None = None,
               cli: str | os.PathLike[str] | None = None, client: Any = None,
               w_range: tuple[float, float] = (1e-6, 1e6), rtol: float = 1e-3, max_segments: int = 2000,
               loads: Sequence[WallLoad] | None = None, sharp_front: bool = True, positive_phase: bool = True,
               plot: str | os.PathLike[str] | None = None, ax: Any = None) -> "pd.DataFrame":
    """The iso-damage curves of `structure` (Sdof parameters: mass, stiffness,
    yield_resistance, area; optionally damping / damping_ratio) for the ductilities `mu`.
    For every scaled standoff in `z` (m/kg^(1/3)): one SphBlast run of 1 kg with a rigid wall
    at z m (`particles` per charge radius; see wall_load), or the given `loads`; then for
    every (z, mu) the bisection on the charge mass (charge_for_ductility) on dask through
    sphblast.sweep's task hook (`client` as in sweep: None = a local cluster). z and mu are
    lists of values or single numbers. Returns one row per (z, mu), in this column order:
    z, mu, charge_mass (kg; NaN if out of reach in w_range), standoff (m, z W^(1/3)), impulse
    (positive-phase reflected impulse, Pa s), peak_pressure (peak reflected OVERpressure,
    Pa), ductility (reached), evaluations, bracketed, status, error; attrs["units"] gives
    the units. Every input (z, mu, structure, w_range: 0 < low < high, rtol > 0,
    max_segments, particles) is checked before anything runs (ValueError / ParameterError). sharp_front, positive_phase: idealise each 1 kg load first
    (WallLoad.sharp_front, WallLoad.positive_phase; the impulse and peak reported are those of
    the load applied). With `plot` (a .png path) or `ax` draws the curves in the
    (impulse, peak pressure) plane with the asymptotes (see plot_pi)."""
    from .sweeps import sweep

    zs = [_positive("z", x) for x in _values("z", z)]
    mus = [_positive("mu", x) for x in _values("mu", mu)]
    if not zs or not mus:
        raise ValueError("z and mu must each hold at least one value")
    _structure(structure)
    w_range, rtol, max_segments = _bisection_settings(w_range, rtol, max_segments)
    if loads is None and (isinstance(particles, bool) or not isinstance(particles, int) or particles < 2):
        raise ValueError(f"particles = {particles!r}: must be an integer >= 2")
    sdof = find_sdof(sdof_fmu)
    mdl = _fmu.model(sdof)
    canon = tuple((k, float(v)) for k, v in _sdof_parameters(mdl, structure).items())
    if loads is None:
        loads = [wall_load(x, particles=particles, cli=cli) for x in zs]
    else:
        have = {ld.z for ld in loads}
        if not set(zs) <= have:
            raise ValueError(f"loads lack z = {sorted(set(zs) - have)}")
    loads = [ld.sharp_front() if sharp_front else ld for ld in loads]
    loads = [ld.positive_phase() if positive_phase else ld for ld in loads]
    task = PiTask(str(sdof), canon, tuple(loads), w_range, rtol, max_segments)
    df = sweep({"z": zs, "mu": mus}, client=client, task=task)
    df["standoff"] = df["z"] * df["charge_mass"] ** (1 / 3)
    df = df[PI_COLUMNS]  # the documented order (and no "case" column)
    df.attrs["units"] = dict(PI_UNITS)
    if plot is not None or ax is not None:
        plot_pi(df, structure, ax=ax, out=plot)
    return df


def plot_pi(df: "pd.DataFrame", structure: Mapping[str, Any], ax: Any = None,
            out: str | os.PathLike[str] | None = None, title: str | None = None) -> Any:
    """Draw the iso-damage curves of a pi_diagram frame (impulse on x, peak reflected
    overpressure on y, log-log) with each mu's impulsive (vertical) and quasi-static
    (horizontal) asymptotes; save to `out` if given. Returns the axes."""
    import matplotlib

    if ax is None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if ax is None:
        fig, ax = plt.subplots(figsize=(7, 5.5))
    ok = df[df["bracketed"].astype(bool)]
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for j, (m, g) in enumerate(ok.groupby("mu")):
        c = colors[j % len(colors)]
        g = g.sort_values("z")
        ax.plot(g["impulse"], g["peak_pressure"], "o-", color=c, label=f"mu = {m:g} (SDOF FMU, SphBlast load)")
        ax.axvline(impulsive_asymptote(m, structure), color=c, ls="--", lw=1)
        ax.axhline(quasi_static_asymptote(m, structure), color=c, ls=":", lw=1)
        for _, r in g.iterrows():
            ax.annotate(f"Z={r['z']:g}", (r["impulse"], r["peak_pressure"]), fontsize=6, xytext=(3, 3),
                        textcoords="offset points", color=c)
    ax.plot([], [], "k--", lw=1, label="impulsive asymptote")
    ax.plot([], [], "k:", lw=1, label="quasi-static asymptote")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("reflected positive-phase impulse i, Pa s")
    ax.set_ylabel("peak reflected overpressure P, Pa")
    ax.set_title(title or "P-I diagram (rigid wall, one-way, Hopkinson-Cranz-scaled)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    if out is not None:
        ax.figure.tight_layout()
        ax.figure.savefig(out, dpi=130)
    return ax


__all__ = ["pi_diagram", "plot_pi", "wall_load", "WallLoad", "charge_for_ductility", "sdof_ductility",
           "impulsive_asymptote", "quasi_static_asymptote", "natural_period", "find_sdof", "find_cli", "PiTask"]
