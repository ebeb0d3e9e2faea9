"""Probe pressure histories of the benchmark scenes against the exact Riemann solution at
the probe positions (L1 over time), for every Riemann solver, run through the FMU with
`simulate_fmu` at the default resolution (particles = 400).

Error measure, over the 8 automatic probes x_k and the 100 communication points t_j:

    e = sum_kj |p(x_k, t_j) - p_exact(x_k, t_j)| / sum_kj |p_exact(x_k, t_j)|

Bounds: measured values (see MEASURED) times 1.5, rounded up. They are first-order SPH
errors: every shock and contact is smeared over a few smoothing lengths (h = 1.3 dx,
dx = 1/400), so a probe that a shock passes sees a ramp of ~3 h / shock speed instead of a
jump, and each jump contributes about (jump size) x (smearing time) to the time integral;
the relative L1 is then a few percent. Is LLF, the most diffusive solver, worse? Measured: no, the three solvers are within 0.1-1 % of each other here; the pair
interaction's dissipation matters less than the smoothing at this resolution. sjogreen
(near-vacuum, p* = 0.0019: tiny pressures make relative errors large) has the largest
errors, 3.4-4.3 %; collision the smallest (0.4 %).
"""

import math

import numpy as np
import pytest

from conftest import run
from exact_riemann import SCENES, TORO_STAR, ExactRiemann

SOLVERS = ["llf", "hll", "exact"]

# Relative L1 of the probe pressure histories, measured with this FMU (particles = 400).
MEASURED = {
    ("sod", "llf"): 0.0144,
    ("sod", "hll"): 0.0143,
    ("sod", "exact"): 0.0149,
    ("sjogreen", "llf"): 0.0347,
    ("sjogreen", "hll"): 0.0337,
    ("sjogreen", "exact"): 0.0434,
    ("blast_left", "llf"): 0.0170,
    ("blast_left", "hll"): 0.0172,
    ("blast_left", "exact"): 0.0124,
    ("blast_right", "llf"): 0.0170,
    ("blast_right", "hll"): 0.0170,
    ("blast_right", "exact"): 0.0119,
    ("collision", "llf"): 0.0042,
    ("collision", "hll"): 0.0040,
    ("collision", "exact"): 0.0038,
    ("riemann", "llf"): 0.0148,
    ("riemann", "hll"): 0.0147,
    ("riemann", "exact"): 0.0153,
}

# 1.5 x measured, rounded up to 3 decimals: room for round-off-level changes of the solver
# (and for the exact solver that is still being finished), not for a regression.
BOUND = {k: math.ceil(1500 * v) / 1000 for k, v in MEASURED.items()}


def probe_positions(scene):
    a, b = (0.0, 1.0)  # the scenes' window; riemann: (x0 - 0.5, x0 + 0.5) with x0 = 0.5
    return [a + (k - 0.5) * (b - a) / 8 for k in range(1, 9)]


def test_reference_sampler_reproduces_toros_star_states():
    for name, (ps, us) in TORO_STAR.items():
        left, right, _ = SCENES[name]
        e = ExactRiemann(left, right)
        assert e.ps == pytest.approx(ps, rel=2e-4, abs=1e-5)
        assert e.us == pytest.approx(us, rel=2e-4, abs=1e-5)


def l1_error(fmu, enum, scene, solver, particles=None):
    left, right, t_end = SCENES[scene]
    sv = {"order": 1}  # the first-order scheme that MEASURED was taken with (order 2: below)
    if particles:
        sv["particles"] = particles
    names = [f"probe[{k}].pressure" for k in range(1, 9)]
    r = run(fmu, scene=enum["scene"][scene], solver=enum["riemann_solver"][solver], stop=t_end, interval=t_end / 100, outputs=names, start_values=sv)
    ex = ExactRiemann(left, right)
    xs = probe_positions(scene)
    num = den = 0.0
    for k, x in enumerate(xs):
        p = r[names[k]][1:]
        pe = np.array([ex.sample(x, t)[2] for t in r["time"][1:]])
        assert np.all(np.isfinite(p))
        num += np.abs(p - pe).sum()
        den += np.abs(pe).sum()
    return num / den


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("scene", list(SCENES))
def test_probe_pressure_histories_match_the_exact_solution(fmu, enum, scene, solver):
    e = l1_error(fmu, enum, scene, solver)
    print(f"L1 {scene} {solver}: {e:.4f}")
    bound = BOUND.get((scene, solver), 1.0)
    assert e < bound, f"{scene}/{solver}: relative L1 {e:.4f} >= {bound}"


def test_probe_errors_fall_with_resolution(fmu, enum):
    """First-order convergence of the probe histories (sod, HLL): 100 -> 200 -> 400."""
    e = [float(l1_error(fmu, enum, "sod", "hll", particles=n)) for n in (100, 200, 400)]
    print("sod hll L1 at 100/200/400 particles:", e)  # measured 0.0500, 0.0254, 0.0143
    # Each doubling of the resolution must cut the error by 30 % at least (measured: ~50 %).
    assert e[1] < 0.7 * e[0] and e[2] < 0.7 * e[1]


# Order 2 (the face form) through the FMU: relative L1 of the probe histories, measured with
# HLL and the exact solver at particles = 400 (order 1 in the comment).
MEASURED_ORDER_2 = {
    ("sod", "hll"): 0.0069,  # 0.0148
    ("sod", "exact"): 0.0064,  # 0.0149
    ("sjogreen", "hll"): 0.0116,  # 0.0336
    ("blast_left", "hll"): 0.0028,  # 0.0171
    ("blast_left", "exact"): 0.0031,  # 0.0124
    ("blast_right", "hll"): 0.0035,  # 0.0171
    ("collision", "hll"): 0.0017,  # 0.0042
    ("collision", "exact"): 0.0018,  # 0.0038
    # hllc (not one of the paper's solvers; order 1 in the comment is HLL's)
    ("sod", "hllc"): 0.0064,  # 0.0148
    ("blast_left", "hllc"): 0.0032,  # 0.0171
    ("collision", "hllc"): 0.0018,  # 0.0042
}


@pytest.mark.parametrize("scene,solver", list(MEASURED_ORDER_2))
def test_order_2_probe_histories(fmu, enum, scene, solver):
    left, right, t_end = SCENES[scene]
    names = [f"probe[{k}].pressure" for k in range(1, 9)]
    r = run(fmu, scene=enum["scene"][scene], solver=enum["riemann_solver"][solver], stop=t_end, interval=t_end / 100,
            outputs=names, start_values={"order": 2, "limiter": enum["limiter"]["van_leer"]})
    ex = ExactRiemann(left, right)
    num = den = 0.0
    for k, x in enumerate(probe_positions(scene)):
        p = r[names[k]][1:]
        pe = np.array([ex.sample(x, t)[2] for t in r["time"][1:]])
        assert np.all(np.isfinite(p))
        num += np.abs(p - pe).sum()
        den += np.abs(pe).sum()
    e = num / den
    print(f"{scene}/{solver} order 2: relative L1 {e:.4f}")
    bound = math.ceil(1500 * MEASURED_ORDER_2[(scene, solver)]) / 1000
    assert e < bound, f"{scene}/{solver} order 2: relative L1 {e:.4f} >= {bound}"
    # And clearly below order 1's bound for the same scene and solver (HLL's for hllc).
    assert e < 0.7 * BOUND[(scene, "hll" if solver == "hllc" else solver)]
