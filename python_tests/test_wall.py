"""free_air with a rigid wall at standoff (wall.standoff): the load on the wall through fmpy
against Kingery-Bulmash's normally reflected curve, a wall at rest does no work, a moving
wall sits at R + u t and takes work, and bad standoffs are errors with a message."""

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

from conftest import run

P0 = 101325.0
# Kingery-Bulmash normally reflected peak overpressure for 1 kg TNT at 5 m (Z = 5 m/kg^(1/3)), kPa.
KB_REFLECTED_5M = 70.0
WALL = ["wall_pressure", "wall_peak_pressure", "wall_impulse", "wall_arrival_time", "wall_position", "wall_work"]


def tnt(enum, particles, standoff, **extra):
    sv = {"geometry": enum["geometry"]["spherical"], "charge.model": enum["charge.model"]["tnt"], "charge.mass": 1.0,
          "particles": particles, "wall.standoff": standoff}
    sv.update(extra)
    return sv


def test_wall_at_rest_sees_the_reflected_peak(fmu, enum):
    r = run(fmu, scene=enum["scene"]["free_air"], stop=0.01, interval=1e-3, outputs=WALL, start_values=tnt(enum, 20, 5.0))
    peak = r["wall_peak_pressure"][-1] - P0
    print(f"wall at 5 m: peak overpressure {peak:.4e} Pa ({peak / (KB_REFLECTED_5M * 1e3):.3f} of KB), "
          f"arrival {r['wall_arrival_time'][-1]:.4e} s, impulse {r['wall_impulse'][-1]:.4e} Pa s")
    assert abs(peak / (KB_REFLECTED_5M * 1e3) - 1) < 0.10, peak
    assert r["wall_pressure"][0] == pytest.approx(P0, rel=1e-9)
    assert r["wall_arrival_time"][0] == -1.0 and 0 < r["wall_arrival_time"][-1] < 0.01
    assert np.all(np.diff(r["wall_peak_pressure"]) >= 0)
    assert np.all(r["wall_peak_pressure"] >= r["wall_pressure"])
    assert r["wall_impulse"][-1] > 0
    assert np.all(r["wall_work"] == 0.0)
    assert np.all(r["wall_position"] == 5.0)


def test_moving_wall_moves_and_takes_work(fmu, enum):
    inp = np.array([(0.0, 20.0), (1e-3, 20.0)], dtype=[("time", np.float64), ("wall_velocity", np.float64)])
    r = run(fmu, scene=enum["scene"]["free_air"], stop=1e-3, interval=2e-4, outputs=WALL, input=inp,
            start_values=tnt(enum, 10, 5.0))
    np.testing.assert_allclose(r["wall_position"], 5.0 + 20.0 * r["time"], rtol=0, atol=1e-12)
    # The work at the pressure of the simple rarefaction the receding wall sends into the air
    # at rest (the blast arrives later): p = p0 (1 - (g - 1) u / (2 c0))^(2 g / (g - 1)).
    g, u = 1.4, 20.0
    c0 = (g * P0 / 1.225) ** 0.5
    p = P0 * (1 - 0.5 * (g - 1) * u / c0) ** (2 * g / (g - 1))
    assert r["wall_work"][-1] == pytest.approx(p * u * 1e-3, rel=0.02)
    assert np.all(np.diff(r["wall_work"]) > 0)


def failing(fmu, start_values):
    log = []

    def logger(env, instance, status, category, message):
        log.append((status, message.decode()))

    with pytest.raises(FMICallException) as e:
        simulate_fmu(fmu, logger=logger, start_values=start_values, stop_time=1e-3, output_interval=1e-3)
    assert e.value.status == 3, "fmi2Error"
    return [m for s, m in log if s >= 3]


def test_bad_wall_standoff_is_an_error_with_a_message(fmu, enum):
    errors = failing(fmu, dict(tnt(enum, 10, 0.05), scene=enum["scene"]["free_air"]))
    assert any("wall.standoff = 0.05 m is out of range" in m and "beyond 2 charge radii" in m for m in errors), errors
    errors = failing(fmu, {"scene": enum["scene"]["sod"], "wall.standoff": 3.0})
    assert any("wall.standoff = 3 but scene sod" in m and "allowed: 0" in m for m in errors), errors
    errors = failing(fmu, {"wall.standoff": -1.0})
    assert any("wall.standoff = -1 is out of range" in m for m in errors), errors
