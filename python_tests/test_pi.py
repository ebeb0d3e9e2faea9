"""sphblast.pi: P-I diagrams of Sdof.fmu under SphBlast wall loads.

The asymptotes against the FMU (a very short pulse, a very long constant load), the bisection
on the charge mass, bad inputs, and one small end-to-end diagram through the command line
(`sphblast run --wall-csv`, target/release/sphblast or $SPHBLAST_CLI) and sphblast.sweep.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python" / "src"))

from sphblast import pi  # noqa: E402
from sphblast.fmu import ParameterError  # noqa: E402

# A 1.5 m2 panel: T = 2 pi sqrt(M/K) = 6.3 ms, yield 30 kN at x_e = 0.3 mm. area != 1 so that a
# wrong power of A in an asymptote shows.
PANEL = {"mass": 100.0, "stiffness": 1.0e8, "yield_resistance": 3.0e4, "area": 1.5}


def pulse(p: float, duration: float, n: int = 4) -> tuple[list[float], list[float]]:
    """A rectangular overpressure pulse p over [0, duration] as a history whose trapezoid
    means are p on every interval but the edges' (sharp rise, sharp fall)."""
    eps = duration * 1e-9
    t = [0.0, eps] + [eps + (duration - 2 * eps) * k / n for k in range(1, n + 1)] + [duration]
    q = [p] * (len(t) - 1) + [0.0]
    return t, q


@pytest.mark.parametrize("mu", [0.5, 1.0, 2.0, 5.0, 10.0])
def test_a_short_pulse_reproduces_the_impulsive_asymptote(sdof_fmu, mu):
    i = pi.impulsive_asymptote(mu, PANEL)
    td = pi.natural_period(PANEL) * 1e-4
    t, q = pulse(i / td, td)
    got = pi.sdof_ductility(t, q, PANEL, fmu=sdof_fmu)
    assert got == pytest.approx(mu, rel=0.01), (mu, got)


@pytest.mark.parametrize("mu", [0.5, 1.0, 2.0, 5.0, 10.0])
def test_a_long_constant_load_reproduces_the_quasi_static_asymptote(sdof_fmu, mu):
    p = pi.quasi_static_asymptote(mu, PANEL)
    t, q = pulse(p, 50 * pi.natural_period(PANEL))
    got = pi.sdof_ductility(t, q, PANEL, fmu=sdof_fmu)
    assert got == pytest.approx(mu, rel=0.01), (mu, got)
    # 5 % below the asymptote's pressure: clearly less damage (for mu > 1 the curve is steep).
    t, q = pulse(0.95 * p, 50 * pi.natural_period(PANEL))
    assert pi.sdof_ductility(t, q, PANEL, fmu=sdof_fmu) < 0.97 * mu


def test_asymptote_formulas():
    m, k, ru, a = PANEL["mass"], PANEL["stiffness"], PANEL["yield_resistance"], PANEL["area"]
    xe = ru / k
    assert pi.impulsive_asymptote(3.0, PANEL) == pytest.approx(math.sqrt(2 * m * ru * xe * 2.5) / a, rel=1e-12)
    assert pi.quasi_static_asymptote(3.0, PANEL) == pytest.approx(ru * (1 - 1 / 6) / a, rel=1e-12)
    # Continuous at mu = 1 (elastic branch below).
    assert pi.impulsive_asymptote(1 - 1e-12, PANEL) == pytest.approx(pi.impulsive_asymptote(1.0, PANEL), rel=1e-9)
    assert pi.quasi_static_asymptote(1 - 1e-12, PANEL) == pytest.approx(pi.quasi_static_asymptote(1.0, PANEL), rel=1e-9)


def friedlander_load(z: float, p0: float, t0: float, n: int = 400) -> pi.WallLoad:
    """A synthetic 1 kg wall load: arrival at 1 ms, a linear decay p0 (1 - s/t0) with a
    Friedlander tail, then a small negative phase."""
    ta = 1e-3
    t, q = [0.0, ta], [0.0, 0.0]
    for k in range(n + 1):
        s = 3 * t0 * k / n
        t.append(ta + s + 1e-9)
        q.append(p0 * (1 - s / t0) * math.exp(-s / t0))
    return pi.WallLoad(z, tuple(t), tuple(q))


def test_bisection_finds_the_charge_of_the_ductility(sdof_fmu):
    load = friedlander_load(5.0, 2.0e5, 2.0e-3)
    for mu in (1.0, 3.0):
        r = pi.charge_for_ductility(load, mu, PANEL, fmu=sdof_fmu, rtol=1e-4)
        assert r["bracketed"]
        assert r["ductility"] == pytest.approx(mu, rel=2e-3), r
        # Independently: the scaled load at the found charge, through sdof_ductility.
        t, q = load.scaled(r["charge_mass"])
        assert pi.sdof_ductility(t, q, PANEL, fmu=sdof_fmu) == pytest.approx(mu, rel=2e-3)
        assert r["impulse"] == pytest.approx(load.impulse * r["charge_mass"] ** (1 / 3), rel=1e-12)
        # Between the asymptotes (any pulse decaying from its peak lies above and right of both).
        assert r["impulse"] > pi.impulsive_asymptote(mu, PANEL)
        assert r["peak_pressure"] > pi.quasi_static_asymptote(mu, PANEL)
    # A peak below the quasi-static asymptote never reaches mu: not bracketed, NaN.
    weak = friedlander_load(20.0, 0.5 * pi.quasi_static_asymptote(2.0, PANEL), 2.0e-3)
    r = pi.charge_for_ductility(weak, 2.0, PANEL, fmu=sdof_fmu)
    assert not r["bracketed"] and math.isnan(r["charge_mass"]) and math.isnan(r["impulse"])


def test_hopkinson_cranz_scaling_of_a_load():
    load = friedlander_load(5.0, 2.0e5, 2.0e-3)
    t, q = load.scaled(8.0)
    assert t == pytest.approx([2 * x for x in load.t]) and q == list(load.q)
    assert load.peak == pytest.approx(2.0e5)
    # The positive phase of p0 (1 - s/t0) e^(-s/t0) from 0 to t0 is p0 t0 / e.
    assert load.impulse == pytest.approx(2.0e5 * 2.0e-3 / math.e, rel=1e-3)


@pytest.mark.parametrize("call, match", [
    (lambda: pi.impulsive_asymptote(0.0, PANEL), "mu = 0.0"),
    (lambda: pi.quasi_static_asymptote(-1.0, PANEL), "mu = -1.0"),
    (lambda: pi.impulsive_asymptote(2.0, {"mass": 1.0, "stiffness": 1.0}), "lacks yield_resistance, area"),
    (lambda: pi.quasi_static_asymptote(2.0, {**PANEL, "area": 0.0}), "area = 0.0"),
    (lambda: pi.WallLoad(1.0, (0.0, 0.0), (1.0, 2.0)), "must increase"),
    (lambda: pi.WallLoad(1.0, (0.0,), (1.0,)), "same length >= 2"),
    (lambda: friedlander_load(5.0, 1e5, 1e-3).scaled(-2.0), "charge mass = -2.0"),
    (lambda: pi.wall_load(-3.0), "z = -3.0"),
    (lambda: pi.wall_load(3.0, particles=1), "particles = 1"),
    (lambda: pi.pi_diagram([], [2.0], PANEL), "at least one value"),
    (lambda: pi.pi_diagram([5.0], [2.0], {"mass": 1.0}), "lacks stiffness"),
])
def test_bad_inputs_are_clear_errors(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_bad_inputs_needing_the_fmu(sdof_fmu):
    load = friedlander_load(5.0, 2.0e5, 2.0e-3)
    with pytest.raises(ValueError, match="needs low < high"):
        pi.charge_for_ductility(load, 2.0, PANEL, fmu=sdof_fmu, w_range=(10.0, 1.0))
    with pytest.raises(ParameterError, match="damping_ratio = -0.1 is not accepted"):
        pi.sdof_ductility(load.t, load.q, {**PANEL, "damping_ratio": -0.1}, fmu=sdof_fmu)
    with pytest.raises(ParameterError, match="'colour' is not a variable"):
        pi.sdof_ductility(load.t, load.q, {**PANEL, "colour": 1.0}, fmu=sdof_fmu)
    with pytest.raises(ValueError, match="ambient_pressure is set here"):
        pi.sdof_ductility(load.t, load.q, {**PANEL, "ambient_pressure": 1e5}, fmu=sdof_fmu)
    with pytest.raises(ValueError, match=r"loads lack z = \[7.0\]"):
        pi.pi_diagram([5.0, 7.0], [2.0], PANEL, sdof_fmu=sdof_fmu, loads=[load])
    with pytest.raises(FileNotFoundError, match="not found"):
        pi.sdof_ductility(load.t, load.q, PANEL, fmu="no-such.fmu")


def test_small_diagram_end_to_end(sdof_fmu):
    """Two scaled standoffs through the command line (N = 8) and the sweep (in-process dask)."""
    try:
        cli = pi.find_cli()
    except FileNotFoundError as e:
        pytest.fail(str(e))
    from dask.distributed import Client

    zs, mus = [4.0, 8.0], [2.0]
    with Client(processes=False, n_workers=1, threads_per_worker=2, dashboard_address=":0") as c:
        df = pi.pi_diagram(zs, mus, PANEL, particles=8, cli=cli, sdof_fmu=sdof_fmu, client=c, rtol=1e-3)
    assert list(df["z"]) == zs and (df["status"] == "ok").all(), df
    assert df["bracketed"].all()
    assert ((df["ductility"] - 2.0).abs() < 0.01).all(), df
    # Closer in = higher pressure, less charge for the same damage; standoff = z W^(1/3).
    assert df["peak_pressure"].iloc[0] > df["peak_pressure"].iloc[1]
    assert df["charge_mass"].iloc[0] < df["charge_mass"].iloc[1]
    assert df["standoff"].tolist() == pytest.approx((df["z"] * df["charge_mass"] ** (1 / 3)).tolist())
    assert (df["impulse"] > pi.impulsive_asymptote(2.0, PANEL)).all()
    assert (df["peak_pressure"] > pi.quasi_static_asymptote(2.0, PANEL)).all()


def test_sharp_front_and_positive_phase():
    # A rise over 1 ... 1.5 ms to 1e5 Pa, a decay to 4e4 Pa at 3 ms, negative from 3.8 ms.
    t = (0.0, 1e-3, 1.25e-3, 1.5e-3, 3e-3, 4e-3, 4.5e-3)
    q = (0.0, 0.0, 5e4, 1e5, 4e4, -1e4, -2e4)
    ld = pi.WallLoad(3.0, t, q)
    s = ld.sharp_front()
    # The rise is gone: the peak right at the arrival (1.25 ms, the first sample above 1e-3
    # of the peak), the decay moved back by the 0.25 ms rise.
    assert s.peak == 1e5
    k = s.q.index(1e5)
    assert s.t[k - 1] == 1.25e-3 and s.q[k - 1] == 0.0 and s.t[k] - 1.25e-3 < 1e-9
    assert s.t[k + 1] == pytest.approx(3e-3 - 0.25e-3)
    p = s.positive_phase()
    # Cut at the zero crossing between 2.75 ms (4e4) and 3.75 ms (-1e4): at 3.55 ms.
    assert p.t[-1] == pytest.approx(3.55e-3) and p.q[-1] == 0.0 and min(p.q) == 0.0
    # Trapezoids: (1e5 + 4e4) / 2 over 1.5 ms, 4e4 / 2 over 0.8 ms.
    assert p.impulse == pytest.approx(0.5 * (1e5 + 4e4) * 1.5e-3 + 0.5 * 4e4 * 0.8e-3, rel=1e-6)
    # Idempotent, and a load already sharp / positive is returned unchanged.
    assert p.sharp_front() == p and p.positive_phase() == p


def test_segments_keep_the_impulse_and_the_front():
    load = friedlander_load(5.0, 2.0e5, 2.0e-3, n=3000).sharp_front().positive_phase()
    for m in (10, 100, 5000):
        dts, ps = pi._segments(load.t, load.q, m)
        total = sum(d * p for d, p in zip(dts, ps))
        assert total == pytest.approx(load.impulse, rel=1e-9)
        assert len(dts) <= m + 1
        # The quiet time before the arrival is one segment; the next one starts at the front.
        assert dts[0] == pytest.approx(1e-3) and ps[0] == 0.0
        # (native: the sharp front's own 1e-6-short interval at half the peak, then the peak)
        assert max(ps[1:3]) > (0.9 if m > 10 else 0.5) * 2.0e5


class _Untouchable:
    """A `client` that must never be used: the checks below come before any run (sweep
    would raise TypeError on this object)."""


@pytest.mark.parametrize("kw, match", [
    ({"structure": {**PANEL, "ambient_pressure": 0.0}}, "ambient_pressure = 0.0 is not accepted"),
    ({"w_range": (1e3, 1e-3)}, r"w_range = \(1000.0, 0.001\): needs low < high"),
    ({"w_range": (0.0, 1.0)}, "w_range low = 0.0: must be a finite number > 0"),
    ({"w_range": 5.0}, "w_range = 5.0: give \\(low, high\\)"),
    ({"rtol": 0}, "rtol = 0: must be a finite number > 0"),
    ({"max_segments": 0}, "max_segments = 0: must be an integer >= 1"),
    ({"structure": {**PANEL, "damping_ratio": -1.0}}, "damping_ratio = -1.0 is not accepted"),
])
def test_pi_diagram_checks_its_inputs_before_anything_runs(sdof_fmu, kw, match):
    load = friedlander_load(5.0, 2.0e5, 2.0e-3)
    args = {"structure": PANEL, **kw}
    with pytest.raises(ValueError, match=match):
        pi.pi_diagram([5.0], [2.0], args.pop("structure"), sdof_fmu=sdof_fmu, loads=[load], client=_Untouchable(),
                      **args)


def test_pi_diagram_takes_single_numbers_and_keeps_the_documented_column_order(sdof_fmu):
    from dask.distributed import Client

    load = friedlander_load(5.0, 2.0e5, 2.0e-3)
    with Client(processes=False, n_workers=1, threads_per_worker=1, dashboard_address=":0") as c:
        one = pi.pi_diagram(5.0, 2.0, PANEL, sdof_fmu=sdof_fmu, loads=[load], client=c)
        listed = pi.pi_diagram([5.0], [2.0], PANEL, sdof_fmu=sdof_fmu, loads=[load], client=c)
    assert one.equals(listed) and len(one) == 1 and one["status"].tolist() == ["ok"]
    # The order docs/python.md gives.
    assert list(one.columns) == ["z", "mu", "charge_mass", "standoff", "impulse", "peak_pressure", "ductility",
                                 "evaluations", "bracketed", "status", "error"]
    assert one.attrs["units"]["peak_pressure"] == "Pa" and one.attrs["units"]["charge_mass"] == "kg"
    with pytest.raises(ValueError, match="mu = '2': give a number or a list"):
        pi.pi_diagram(5.0, "2", PANEL, sdof_fmu=sdof_fmu, loads=[load], client=_Untouchable())
