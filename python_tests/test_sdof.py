"""Sdof.fmu (the SDOF structure to couple with SphBlast.fmu) in fmpy: valid, its responses
against closed forms, the energy balance, and clear errors for bad parameters.

Value references come from the FMU's modelDescription.xml. Tolerances: the errors measured
here (printed with -s) are 1e-16 to 1.4e-14 for the responses, checked at 1e-10, and 9.4e-14
for the energy balance, checked at 1e-12.
"""

import math
import os
import re
import subprocess
import tempfile
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu, supported_platforms
from fmpy.validation import validate_fmu

from conftest import SDOF_BUILD_RECORD, Slave

# fmpy's addLoggerProxy keeps the last registered Python logger process-wide, and every later
# instance (simulate_fmu's too) logs through it: a Slave's logger must outlive them all.
_SLAVES = []


def slave(fmu, md, name):
    s = Slave(fmu, md, name=name)
    _SLAVES.append(s)
    return s

OUTPUTS = [
    "displacement", "velocity", "resistance", "max_displacement", "ductility", "plastic_displacement",
    "kinetic_energy", "strain_energy", "dissipated_energy", "external_work",
]


def initialised(fmu, md, name, stop_time=None):
    """A slave past fmi2ExitInitializationMode with its start values, and the value references."""
    s = slave(fmu, md, name)
    if stop_time is None:
        s.setupExperiment(startTime=0.0)
    else:
        s.setupExperiment(startTime=0.0, stopTime=stop_time)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s, {v.name: v.valueReference for v in md.modelVariables}


def start(md, name):
    return float(next(v for v in md.modelVariables if v.name == name).start)


def test_validate_fmu_reports_no_problem(sdof_fmu):
    assert validate_fmu(sdof_fmu) == []


def test_interface(sdof_md):
    md = sdof_md
    assert md.coSimulation.modelIdentifier == "Sdof"
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert md.modelExchange is None
    by = {v.name: v for v in md.modelVariables}
    assert by["pressure"].causality == "input" and by["pressure"].unit == "Pa"
    for p in ["mass", "stiffness", "damping", "damping_ratio", "yield_resistance", "area", "ambient_pressure",
              "initial_displacement", "initial_velocity"]:
        assert (by[p].causality, by[p].variability, by[p].initial) == ("parameter", "fixed", "exact"), p
        assert by[p].start is not None
    assert float(by["ambient_pressure"].start) == 0.0
    for o in OUTPUTS:
        assert (by[o].causality, by[o].initial) == ("output", "calculated"), o
    assert [u.variable.name for u in md.outputs] == OUTPUTS
    assert all(u.dependencies == [] for u in md.outputs), "no direct feedthrough"
    assert [u.variable.name for u in md.initialUnknowns] == OUTPUTS
    vrs = [v.valueReference for v in md.modelVariables]
    assert len(set(vrs)) == len(vrs)
    # The physical ranges (docs/sdof.md), positive minima where the model needs > 0.
    ranges = {"mass": (1e-6, 1e12), "stiffness": (1e-3, 1e15), "damping": (0.0, 1e15), "damping_ratio": (0.0, 100.0),
              "yield_resistance": (1e-6, 1e30), "area": (1e-6, 1e6)}
    for p, (lo, hi) in ranges.items():
        assert (float(by[p].min), float(by[p].max)) == (lo, hi), p
        assert lo <= float(by[p].start) <= hi, p
    for p in ["ambient_pressure", "initial_displacement", "initial_velocity", "pressure"]:
        assert by[p].min is None and by[p].max is None, p


def test_step_load_elastic_vs_closed_form(sdof_fmu, sdof_md):
    """Undamped, elastic (huge R_u): x = F/K (1 - cos wt), F = A (p - p_amb)."""
    area, p, pamb = 2.0, 1.2e5, 1.0e5
    r = simulate_fmu(
        sdof_fmu,
        start_values={"yield_resistance": 1e12, "area": area, "ambient_pressure": pamb, "pressure": p},
        stop_time=0.2,
        output_interval=1e-4,
        output=OUTPUTS,
    )
    k, m = start(sdof_md, "stiffness"), start(sdof_md, "mass")
    xs = area * (p - pamb) / k
    w = math.sqrt(k / m)
    t = r["time"]
    err = np.max(np.abs(r["displacement"] - xs * (1 - np.cos(w * t)))) / xs
    err_v = np.max(np.abs(r["velocity"] - xs * w * np.sin(w * t))) / (xs * w)
    print(f"step load: max |x - F/K (1 - cos wt)| / (F/K) = {err:.2e}, velocity {err_v:.2e}")
    assert err < 1e-10 and err_v < 1e-10
    assert abs(r["max_displacement"][-1] - 2 * xs) < 1e-10 * xs


def test_damped_step_load_with_fmu2slave(sdof_fmu, sdof_md):
    """zeta = 0.1, load switched on at t1 = 0.01 s: x = F/K (1 - e^(-zw s)(cos wd s + zeta w / wd sin wd s)), s = t - t1."""
    vr = {v.name: v.valueReference for v in sdof_md.modelVariables}
    s = slave(sdof_fmu, sdof_md, "damped")
    zeta, f = 0.1, 3.0e4
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["damping_ratio"], vr["yield_resistance"]], [zeta, 1e12])
    s.enterInitializationMode()
    s.exitInitializationMode()
    k, m = start(sdof_md, "stiffness"), start(sdof_md, "mass")
    w = math.sqrt(k / m)
    wd = w * math.sqrt(1 - zeta**2)
    h, t1, worst = 2.5e-4, 0.01, 0.0
    for i in range(800):
        t = i * h
        s.setReal([vr["pressure"]], [f if t >= t1 - 1e-12 else 0.0])
        s.doStep(t, h)
        tt = (i + 1) * h - t1
        exact = 0.0 if tt <= 0 else f / k * (1 - math.exp(-zeta * w * tt) * (math.cos(wd * tt) + zeta * w / wd * math.sin(wd * tt)))
        worst = max(worst, abs(s.getReal([vr["displacement"]])[0] - exact) / (f / k))
    print(f"damped step load (FMU2Slave): max error / (F/K) = {worst:.2e}")
    assert worst < 1e-10
    s.terminate()
    s.freeInstance()


@pytest.mark.parametrize("ratio", [0.6, 0.75, 0.95])
def test_elastic_plastic_max_displacement(sdof_fmu, sdof_md, ratio):
    """Undamped EPP, step load F = ratio R_u: F x_m = R_u (x_m - x_e / 2) => x_m = R_u x_e / (2 (R_u - F))."""
    ru, k = start(sdof_md, "yield_resistance"), start(sdof_md, "stiffness")
    xe = ru / k
    xm = ru * xe / (2 * (ru - ratio * ru))
    r = simulate_fmu(sdof_fmu, start_values={"pressure": ratio * ru}, stop_time=0.3, output_interval=1e-3, output=OUTPUTS)
    e = abs(r["max_displacement"][-1] - xm) / xm
    print(f"EPP F/R_u = {ratio}: |x_m - exact| / x_m = {e:.2e}, ductility {r['ductility'][-1]:.6f}")
    assert e < 1e-10
    assert abs(r["ductility"][-1] - xm / xe) < 1e-10 * xm / xe
    assert abs(r["plastic_displacement"][-1] - (xm - xe)) < 1e-10 * xm
    assert np.all(np.abs(r["resistance"]) <= ru * (1 + 1e-15))


def test_energy_balance_random_pressures(sdof_fmu, sdof_md):
    """external_work = kinetic + strain + dissipated under random piecewise-constant pressures."""
    vr = {v.name: v.valueReference for v in sdof_md.modelVariables}
    s = slave(sdof_fmu, sdof_md, "energy")
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["damping_ratio"]], [0.05])
    s.enterInitializationMode()
    s.exitInitializationMode()
    rng = np.random.default_rng(3)
    ru = start(sdof_md, "yield_resistance")
    t, worst = 0.0, 0.0
    names = ["external_work", "kinetic_energy", "strain_energy", "dissipated_energy", "ductility"]
    for _ in range(2000):
        h = 10 ** rng.uniform(-6, -2)
        s.setReal([vr["pressure"]], [rng.uniform(-1.5, 1.5) * ru])
        s.doStep(t, h)
        t += h
        w, ke, se, d, mu = s.getReal([vr[n] for n in names])
        worst = max(worst, abs(w - ke - se - d) / (abs(w) + d))
    print(f"energy balance: worst relative residual {worst:.2e} (ductility {mu:.1f}, dissipated {d:.3e} J)")
    assert mu > 1 and d > 0
    assert worst < 1e-12
    s.terminate()
    s.freeInstance()


@pytest.mark.parametrize(
    "name,value,why",
    [("mass", 0.0, "[1e-6, 1e12] kg"), ("stiffness", -1.0, "[0.001, 1e15] N/m"), ("yield_resistance", 0.0, "[1e-6, 1e30] N"),
     ("area", -2.0, "[1e-6, 1e6] m2"), ("damping", -0.5, "[0, 1e15] N.s/m"), ("pressure", float("nan"), "finite"),
     # values that made fmi2DoStep run for seconds to forever before the ranges
     ("mass", 1e-300, "[1e-6, 1e12] kg"), ("damping_ratio", 1e8, "[0, 100]")],
)
def test_bad_parameter_is_an_error_naming_it(sdof_fmu, sdof_md, name, value, why):
    with pytest.raises(Exception):
        simulate_fmu(sdof_fmu, start_values={name: value}, stop_time=0.01)
    vr = {v.name: v.valueReference for v in sdof_md.modelVariables}
    s = slave(sdof_fmu, sdof_md, "bad")
    with pytest.raises(Exception, match="status 3"):
        s.setReal([vr[name]], [value])
    msgs = s.errors()
    assert len(msgs) == 1 and re.search(rf"fmi2SetReal: {name} = \S+ \S* ?is out of range: .*{re.escape(why)}", msgs[0]), msgs
    s.freeInstance()


def test_initial_displacement_beyond_yield_is_refused_at_exit_initialization(sdof_fmu, sdof_md):
    vr = {v.name: v.valueReference for v in sdof_md.modelVariables}
    s = slave(sdof_fmu, sdof_md, "x0")
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["initial_displacement"]], [0.3])
    s.enterInitializationMode()
    with pytest.raises(Exception):
        s.exitInitializationMode()
    assert any("initial_displacement = 0.3 m is out of range" in m for m in s.errors()), s.log
    s.freeInstance()


def test_platforms_include_win64(sdof_fmu):
    """binaries/win64/Sdof.dll next to the .so (docs/windows.md, fmu/tests/win64.rs)."""
    platforms = supported_platforms(sdof_fmu)
    assert "linux64" in platforms
    if "win64" not in platforms and os.environ.get("SPHBLAST_REQUIRE_WIN64") != "1":
        pytest.skip(f"Sdof.fmu has no win64 binary (platforms {platforms}): see cargo fmu's warning")
    assert "win64" in platforms, platforms


def test_binary_exports_only_the_fmi2_functions(sdof_fmu):
    with tempfile.TemporaryDirectory() as tmp:
        with zipfile.ZipFile(sdof_fmu) as z:
            assert "binaries/linux64/Sdof.so" in z.namelist()
            z.extract("binaries/linux64/Sdof.so", tmp)
        so = f"{tmp}/binaries/linux64/Sdof.so"
        syms = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True).stdout.split()
        versions = subprocess.run(["objdump", "-T", so], capture_output=True, text=True, check=True).stdout
        needed = re.findall(r"NEEDED\s+(\S+)", subprocess.run(["objdump", "-p", so], capture_output=True, text=True, check=True).stdout)
    assert all(re.match(r"(libc|libm|libdl|libpthread|librt|libgcc_s|ld-linux.*)\.so", n) for n in needed), needed
    names = [x for x in syms if x.startswith("fmi2")]
    assert len(names) == 34, names
    glibc = max(tuple(int(x) for x in m.group(1).split(".")) for m in re.finditer(r"GLIBC_([0-9.]+)", versions))
    print(f"Sdof.so: {len(names)} fmi2 symbols, highest GLIBC symbol version {'.'.join(map(str, glibc))}")
    record = SDOF_BUILD_RECORD.read_text() if SDOF_BUILD_RECORD.is_file() else ""
    if "zigbuild" in record:
        assert glibc <= (2, 17)


def test_a_step_needing_too_much_work_is_discarded(sdof_fmu, sdof_md):
    """The defaults (T = 62.8 ms) over one step of 1e6 s: 6.4e7 quarter periods, more than the
    250 000 pieces one step may take: fmi2Discard naming the cause, the state unchanged."""
    s, vr = initialised(sdof_fmu, sdof_md, "work")
    s.setReal([vr["pressure"]], [2.0e4])
    with pytest.raises(Exception, match="status 2"):
        s.doStep(0.0, 1e6)
    msgs = [m for (st, c, m) in s.log if st == 2 and c == "logStatusDiscard"]
    assert len(msgs) == 1 and "needs more than the 250000 pieces of work" in msgs[0] and "quarter period" in msgs[0], s.log
    assert s.getReal([vr["displacement"], vr["velocity"]]) == [0.0, 0.0]
    s.freeInstance()


def test_an_unknown_log_category_is_a_warning(sdof_fmu, sdof_md):
    s = slave(sdof_fmu, sdof_md, "cats")
    s.setDebugLogging(True, ["logEvents", "noSuchCategory"])
    assert [(st, c) for (st, c, m) in s.log if "noSuchCategory" in m] == [(1, "logStatusWarning")], s.log
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 1e-3)
    s.terminate()
    s.freeInstance()


@pytest.mark.parametrize("rel,ok", [(0.0, True), (5e-13, True), (1e-9, False), (1e-6, False)])
def test_a_step_past_the_stop_time_is_an_error(sdof_fmu, sdof_md, rel, ok):
    """Only round-off (relative 1e-12) past the stop time of fmi2SetupExperiment."""
    s, _ = initialised(sdof_fmu, sdof_md, "stop", stop_time=1e-3)
    if ok:
        s.doStep(0.0, 1e-3 * (1 + rel))
    else:
        with pytest.raises(Exception, match="status 3"):
            s.doStep(0.0, 1e-3 * (1 + rel))
        assert any("goes past the stop time 0.001 s" in m for m in s.errors()), s.log
    s.freeInstance()


def test_a_corrupted_serialized_state_is_refused(sdof_fmu, sdof_md):
    """Serialized states carry an FNV-1a 64 checksum: a flipped bit is fmi2Error."""
    s, vr = initialised(sdof_fmu, sdof_md, "state")
    s.setReal([vr["pressure"]], [8.0e4])
    for i in range(20):
        s.doStep(i * 1e-3, 1e-3)
    state = s.getFMUstate()
    b = s.serializeFMUstate(state)
    assert len(b) == 184
    s.setFMUstate(s.deSerializeFMUstate(b))
    bad = bytearray(b)
    bad[16] ^= 0x04  # a bit of the mass
    with pytest.raises(Exception, match="status 3"):
        s.deSerializeFMUstate(bytes(bad))
    assert any("the serialized state is corrupted" in m for m in s.errors()), s.log
    s.freeInstance()
