"""libcosimpy (OSP libcosim, FMI Library inside) runs SphBlast.fmu and gets the same
outputs as fmpy; two instances in one execution."""

import numpy as np
import pytest
from fmpy import simulate_fmu

libcosimpy = pytest.importorskip("libcosimpy")
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

from conftest import probes  # noqa: E402

OUT = probes("pressure") + probes("peak_pressure") + probes("impulse") + ["total_energy"]
H_NS = 5000  # 5 us
STEPS = 40


def test_libcosim_gives_the_same_outputs_as_fmpy(fmu, vr):
    ex = CosimExecution.from_step_size(step_size=H_NS)
    a = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="a"))
    b = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="b"))
    assert ex.integer_initial_value(b, vr["particles"], 200)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=STEPS * H_NS)
    got_a = obs.last_real_values(a, [vr[n] for n in OUT])
    got_b = obs.last_real_values(b, [vr[n] for n in OUT])
    ref_a = simulate_fmu(fmu, stop_time=STEPS * H_NS * 1e-9, output_interval=H_NS * 1e-9, output=OUT)
    ref_b = simulate_fmu(fmu, stop_time=STEPS * H_NS * 1e-9, output_interval=H_NS * 1e-9, output=OUT, start_values={"particles": 200})
    # libcosim's communication points are integer nanoseconds converted to seconds, fmpy's are
    # n * h in floating point: the same grid up to round-off, hence rtol instead of bits.
    np.testing.assert_allclose(got_a, [ref_a[n][-1] for n in OUT], rtol=1e-9)
    np.testing.assert_allclose(got_b, [ref_b[n][-1] for n in OUT], rtol=1e-9)
    assert got_a != got_b


def test_libcosim_connection_moves_the_wall(fmu, vr):
    """Two-way coupling through a master: b's right wall (at 2.5 m) follows the gas velocity
    at a's first probe, a piston receding at 3 km/s falling to 0.35 km/s once a's blast
    has passed that probe. The blast passes the probe within one 5 us communication step, so
    the wall jumps from rest to 3 km/s, faster than the ambient gas can follow (escape speed
    2 c0/(gamma - 1) = 1.7 km/s): b's gas parts from the wall at once (a vacuum gap; the
    wall's face has p* = 0) and does no work on it, so b's total energy stays gas + charge
    energy (it can only fall), while the gas next to the wall expands: b's wall pressure
    falls below ambient. a's walls are at rest: its energy is exact too. (libcosim ignores
    Enumeration variables, so both run the default charge scene.)"""
    ex = CosimExecution.from_step_size(step_size=H_NS)
    a = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="a"))
    b = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="b"))
    for s in (a, b):
        assert ex.integer_initial_value(s, vr["particles"], 100)
    assert ex.connect_real_variables(a, vr["probe[1].velocity"], b, vr["wall_velocity"]) == 0
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=STEPS * H_NS)
    u1, e_a, p_a = obs.last_real_values(a, [vr["probe[1].velocity"], vr["total_energy"], vr["wall_pressure"]])
    w, e_b, p_b = obs.last_real_values(b, [vr["wall_velocity"], vr["total_energy"], vr["wall_pressure"]])
    e0 = 1e8 + 101325.0 / 0.4 * 2.5
    assert u1 > 100.0 and w > 100.0  # the connection carries a's value (one step delayed)
    assert e_a == pytest.approx(e0, rel=1e-12), "a's walls are at rest: energy conserved"
    print(f"a: u1 {u1}, energy {e_a}, wall pressure {p_a}; b: wall velocity {w}, energy {e_b}, wall pressure {p_b}")
    assert e_b <= e0 * (1 + 1e-14), "a receding wall cannot give the gas energy"
    assert e_b == pytest.approx(e0, rel=1e-12), "the gas parted from the wall at once: no work"
    assert p_a == pytest.approx(101325.0, rel=1e-9)
    assert p_b < 0.9 * p_a, "the gas expands behind the receding wall"


@pytest.mark.parametrize("case", ["free_air_tnt_llf", "sod_exact"])
def test_libcosim_selects_scene_and_solver_through_the_integer_twins(fmu, vr, enum, case):
    """libcosim ignores Enumerations; the Integer twins (scene_id, riemann_solver_id, ...)
    select the same case, bitwise equal to fmpy's run through the Enumerations (one
    communication step from 0: both masters pass the same t and h)."""
    from conftest import TWIN_OUT, fmpy_twin_reference, twin_cases

    twins, enums, h = twin_cases(enum)[case]
    h_ns = round(h * 1e9)
    ex = CosimExecution.from_step_size(step_size=h_ns)
    s = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="twin"))
    for name, value in twins.items():
        assert ex.integer_initial_value(s, vr[name], value), name
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=h_ns)
    got = obs.last_real_values(s, [vr[n] for n in TWIN_OUT])
    count = obs.last_integer_values(s, [vr["particle_count"]])[0]
    ref = fmpy_twin_reference(fmu, enums, h)
    assert got == [float(ref[n][-1]) for n in TWIN_OUT]
    assert count == ref["particle_count"][-1]
    # Without the solver's twin (the default hllc) the outputs differ: the twin is not ignored.
    hllc = {k: v for k, v in enums.items() if k != "riemann_solver"}
    other = fmpy_twin_reference(fmu, hllc, h)
    assert got != [float(other[n][-1]) for n in TWIN_OUT]
