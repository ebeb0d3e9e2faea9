"""The `charge` scene through the FMU: the planar Sedov law, convergence with resolution,
exact energy bookkeeping of the charge_energy input, and the default experiment.

Planar Sedov-Taylor blast from an instantaneous release E (per unit area, counted in x >= 0
next to the reflecting wall at x = 0) into gas of density rho0:

    R(t) = xi0 (E t^2 / rho0)^(1/3),   xi0 = 1.2290 (gamma = 1.4)

The shock position is read from the probes: probe k at x_k reports the arrival time t_k
(overpressure > 0.1 % of ambient), so R(t_k) should equal x_k. Defaults: E = 1e8 J/m2,
rho0 = 1.225 kg/m3, p0 = 101325 Pa, charge width 0.05 m, tube 2.5 m; automatic probes at
x_k = 0.05 + (k - 0.5) 2.45/8 = 0.203 ... 2.347 m. The shock is strong at every probe: the
measured peak pressure at the farthest probe is 3.2e7 Pa = 313 p0, i.e. Mach ~16 (the
counter-pressure correction to Sedov is O(1/M^2) ~ 0.4 %). The charge's own width makes the
nearest probes (x/w = 4 and 10) depart from the point-source law by a few percent at high
resolution: the solution converges to the finite-width blast there, not to Sedov.
"""

import numpy as np
import pytest

from conftest import run

E, RHO0, P0, XI0 = 1e8, 1.225, 101325.0, 1.2290
W, L = 0.05, 2.5
X = [W + (k - 0.5) * (L - W) / 8 for k in range(1, 9)]
ARR = [f"probe[{k}].arrival_time" for k in range(1, 9)]


def sedov_R(t):
    return XI0 * (E * t * t / RHO0) ** (1.0 / 3.0)


def arrivals(fmu, particles=None):
    sv = {} if particles is None else {"particles": particles}
    r = run(fmu, outputs=ARR + ["probe[8].peak_pressure"], start_values=sv)
    t = np.array([r[a][-1] for a in ARR])
    assert np.all(t > 0), "the shock reached every probe within the default experiment"
    return t, r


_cache = {}


def cached(fmu, n):
    if n not in _cache:
        _cache[n] = arrivals(fmu, n)
    return _cache[n]


def test_sedov_law_at_default_resolution(fmu):
    t, r = cached(fmu, 400)
    err = [(x - sedov_R(tk)) / sedov_R(tk) for x, tk in zip(X, t)]
    print("Sedov errors (x_k - R(t_k))/R(t_k) at 400 particles/m:", [f"{100 * e:+.2f}%" for e in err])
    # measured (order 2, hllc, the defaults): -2.50 -1.46 -1.18 -0.36 -0.07 -0.23 -0.14 +0.00 %.
    # Probes 1 and 2 (x/w = 4 and 10) see the finite-width blast, not the point source: at
    # 1600 particles/m they converge to -4.65 and -2.01 % (order 1: -4.08, -1.86 %), so there
    # the bound is 5 %; from probe 3 on (x/w >= 16) the Sedov law holds within 2 %.
    assert max(abs(e) for e in err[2:]) < 0.02
    assert max(abs(e) for e in err[:2]) < 0.05
    assert r["probe[8].peak_pressure"][-1] > 100 * P0, "strong shock at the farthest probe"


def test_sedov_arrival_times_converge(fmu):
    ts = {n: cached(fmu, n)[0] for n in (100, 200, 400, 800, 1600)}
    # Against the refined run (1600 particles/m) every doubling brings every probe's arrival
    # time closer (measured relative errors at 100 / 200 / 400 / 800: probe 1 0.19 / 0.084 /
    # 0.033 / 0.013, probe 8 0.0086 / 0.0057 / 0.0018 / 0.00085). (The changes between
    # successive resolutions are not monotone at order 2: 100 -> 200 moves probe 8 less than
    # 200 -> 400.)
    errs = [np.abs(ts[n] - ts[1600]) / ts[1600] for n in (100, 200, 400, 800)]
    print("relative arrival-time errors against 1600 particles/m at 100, 200, 400, 800:", errs)
    for coarse, fine in zip(errs, errs[1:]):
        assert np.all(fine < coarse), (coarse, fine)
    # ... and the far probes stay on the Sedov law within 2 % from 200 particles/m on
    # (measured at 800: -1.5 ... -0.2 % on probes 3..8).
    for n in (200, 400, 800):
        err = [(x - sedov_R(tk)) / sedov_R(tk) for x, tk in zip(X, ts[n])]
        print(n, [f"{100 * e:+.2f}%" for e in err])
        assert max(abs(e) for e in err[2:]) < 0.02


def test_total_energy_is_gas_energy_plus_released_charge_energy(fmu):
    # A rising charge_energy: 5e7 at the start, a ramp to 1e8 between 50 and 150 us.
    inp = np.array([(0.0, 5e7), (5e-5, 5e7), (1.5e-4, 1e8), (2e-4, 1e8)], dtype=[("time", np.float64), ("charge_energy", np.float64)])
    r = run(fmu, stop=2e-4, interval=1e-5, input=inp, outputs=["total_energy", "total_mass"])
    e_gas = P0 / 0.4 * L
    # fmpy sets the input u(t) before fmi2DoStep(t, h); the rise to u(t) is released over
    # that step, so the energy at t + h holds u(t): released(t_j) = u(t_{j-1}).
    u = np.interp(r["time"], inp["time"], inp["charge_energy"])
    want = e_gas + np.concatenate([u[:1], u[:-1]])
    rel = np.abs(r["total_energy"] - want) / want
    print("max relative energy bookkeeping error:", rel.max())
    assert rel.max() < 1e-12
    assert np.all(r["total_mass"] == r["total_mass"][0])


def test_wall_pressure_sees_the_reflection(fmu):
    r = run(fmu, stop=3.5e-4, interval=5e-6, outputs=["wall_pressure", "probe[8].pressure"])
    # The shock reaches the wall at 2.5 m near 0.32 ms and reflects: p_wall >> p_incident.
    assert r["wall_pressure"][0] == pytest.approx(P0, rel=1e-9)
    assert r["wall_pressure"].max() > 2 * r["probe[8].pressure"].max()
    # ... but the default experiment (stopTime 0.35 ms) ends before the reflected shock is back
    # at the farthest probe (measured between 0.375 and 0.40 ms): still decaying there.
    p8 = r["probe[8].pressure"]
    assert p8[-1] < 0.75 * p8.max()
