"""Bad values and bad call sequences give an error status and a logged message, never a
crash (the process survives, and the next run works)."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

from conftest import Slave


def failing_run(fmu, **kw):
    log = []

    def logger(env, instance, status, category, message):
        log.append((status, message.decode()))

    with pytest.raises(FMICallException) as e:
        simulate_fmu(fmu, logger=logger, stop_time=kw.pop("stop_time", 2e-5), output_interval=1e-5, **kw)
    assert e.value.status == 3, "fmi2Error"
    return [m for s, m in log if s >= 3]


@pytest.mark.parametrize(
    "start_values, message",
    [
        ({"gamma": math.nan}, "gamma = NaN is not a finite number"),
        ({"gamma": 1.0}, "gamma = 1 is out of range (allowed: > 1 and <= 10)"),
        ({"particles": 1}, "particles = 1 is out of range"),
        ({"cfl": 0.0}, "cfl = 0 is out of range"),
        ({"ambient.density": -1.0}, "ambient.density = -1 is out of range"),
        ({"probe[3].position": 5.0}, "probe[3].position = 5 is out of range (allowed: inside the charge domain [0, 2.5]"),
        ({"charge.width": 3.0}, "charge.width"),
        ({"order": 3}, "order = 3 is out of range (allowed: 1 <= order <= 2)"),
        ({"order": 2, "mode": 2, "riemann_solver": 2}, "mode = 2 (paper) is the paper's first-order scheme: set order = 1 (got 2)"),
        ({"limiter": 7}, "limiter = 7 is not an item of Limiter"),
        ({"order": 1, "riemann_solver": 4, "mode": 2}, "riemann_solver = 1, 2 or 3 (llf, hll, exact; got 4, hllc)"),
        # The defaults are order 2 with hllc: mode paper alone says what else to set.
        ({"mode": 2}, "set order = 1 (got 2) and riemann_solver = 1, 2 or 3 (llf, hll, exact; got 4, hllc)"),
    ],
)
def test_bad_parameters_are_errors_with_a_message(fmu, start_values, message):
    errors = failing_run(fmu, start_values=start_values)
    assert any(message in m for m in errors), errors


def test_a_falling_charge_energy_is_an_error(fmu):
    inp = np.array([(0.0, 1e8), (1e-5, 1e8), (2e-5, 5e7)], dtype=[("time", np.float64), ("charge_energy", np.float64)])
    errors = failing_run(fmu, input=inp, stop_time=3e-5)
    assert any("charge_energy must not fall" in m and "50000000" in m and "100000000" in m for m in errors), errors


def test_the_process_survives_and_the_next_run_works(fmu):
    failing_run(fmu, start_values={"gamma": 0.5})
    r = simulate_fmu(fmu, stop_time=2e-5, output_interval=1e-5, output=["total_mass"])
    assert r["total_mass"][-1] > 0


def test_call_sequence_errors_are_sticky_until_reset(fmu, md, vr):
    s = Slave(fmu, md, "order")
    with pytest.raises(FMICallException) as e:
        s.doStep(0.0, 1e-6)
    assert e.value.status == 3
    assert any("illegal call sequence" in m for m in s.errors())
    with pytest.raises(FMICallException):
        s.setupExperiment(startTime=0.0)
    s.reset()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 1e-6)
    # Wrong type: particles is an Integer.
    with pytest.raises(FMICallException):
        s.setReal([vr["particles"]], [10.0])
    assert any("particles (VR 3) is Integer" in m for m in s.errors()), s.errors()
    s.reset()
    s.freeInstance()


def test_a_failed_step_is_discard_and_the_master_can_roll_back(fmu, md, vr):
    from fmpy.fmi2 import fmi2LastSuccessfulTime, fmi2Terminated

    s = Slave(fmu, md, "discard")
    s.setInteger([vr["particles"]], [100])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 2e-6)
    state = s.getFMUstate()
    before = s.getReal([vr["total_energy"]])
    # The wall would pass through the whole tube (20 m in one step): the time step collapses.
    # (At -1e6 m/s the gas is compressed but the step succeeds, since LLF and HLL use the
    # two-shock impedance in compression.)
    s.setReal([vr["wall_velocity"]], [-1e7])
    with pytest.raises(FMICallException) as e:
        s.doStep(2e-6, 2e-6)
    assert e.value.status == 2, "fmi2Discard"
    assert s.getRealStatus(fmi2LastSuccessfulTime) == 2e-6
    assert s.getBooleanStatus(fmi2Terminated) is False
    assert s.getReal([vr["total_energy"]]) == before
    s.setFMUstate(state)
    s.doStep(2e-6, 2e-6)
    s.freeFMUstate(state)
    s.terminate()
    s.freeInstance()
