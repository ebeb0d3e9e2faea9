"""Every scene with every Riemann solver (and both modes) runs through simulate_fmu with
finite outputs and conserved mass; the tube scenes are checked for accuracy in
test_accuracy.py, charge in test_charge.py."""

import numpy as np
import pytest

from conftest import probes, run

T_END = {"sod": 0.25, "sjogreen": 0.15, "blast_left": 0.012, "blast_right": 0.035, "collision": 0.035,
         "woodward_colella": 0.038, "riemann": 0.2, "charge": 3.5e-4}
SOLVERS = ["llf", "hll", "exact", "hllc"]


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("scene", list(T_END))
def test_scene_and_solver_run(fmu, enum, scene, solver, order):
    t = T_END[scene]
    out = probes("pressure") + probes("peak_pressure") + ["total_mass", "total_energy", "step_count", "particle_count"]
    r = run(fmu, scene=enum["scene"][scene], solver=enum["riemann_solver"][solver], stop=t, interval=t / 20, outputs=out,
            start_values={"particles": 200, "order": order})
    assert r["time"][-1] == pytest.approx(t)
    for n in out:
        assert np.all(np.isfinite(r[n])), n
    assert np.all(r["total_mass"] == r["total_mass"][0]), "mass is exactly conserved"
    assert r["step_count"][-1] > 0
    assert all(r[f"probe[{k}].peak_pressure"][-1] >= r[f"probe[{k}].pressure"].max() for k in range(1, 9))


@pytest.mark.parametrize("scene", ["sod", "charge"])
def test_paper_mode_runs(fmu, enum, scene):
    t = T_END[scene]
    r = run(fmu, scene=enum["scene"][scene], stop=t, interval=t / 10, outputs=["total_energy"],
            start_values={"mode": enum["mode"]["paper"], "order": 1, "riemann_solver": enum["riemann_solver"]["hll"], "particles": 200})
    assert np.all(np.isfinite(r["total_energy"]))
