"""The radial blast scenes through the FMU with fmpy: a 1 kg TNT charge in free air
(spherical, JWL products) reaches the probes in order of radius, the charge_energy input is
ignored by tnt (logged), a Sedov blast runs in each geometry, and the planar scenes refuse a
radial geometry."""

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

from conftest import ROOT, run

P0 = 101325.0


def test_free_air_tnt_probes_rise_in_order_of_radius(fmu, enum):
    log = []

    def logger(env, instance, status, category, message):
        log.append((status, message.decode()))

    names = [f"probe[{k}].{f}" for k in (1, 2) for f in ("pressure", "peak_pressure", "arrival_time")]
    # KB for 1 kg TNT: t_a = 0.6 ms at 1 m and 1.9 ms at 2 m (Z = 1, 2 m/kg^(1/3)); stop at 2.5 ms.
    r = run(fmu, scene=enum["scene"]["free_air"], solver=enum["riemann_solver"]["hll"], stop=2.5e-3, interval=5e-5,
            outputs=names + ["particle_count", "total_energy"],
            start_values={"geometry": enum["geometry"]["spherical"], "charge.model": enum["charge.model"]["tnt"],
                          "charge.mass": 1.0, "probe[1].position": 1.0, "probe[2].position": 2.0, "particles": 10},
            logger=logger, debug_logging=True)
    assert r["time"][-1] == pytest.approx(2.5e-3)
    t1, t2 = r["probe[1].arrival_time"][-1], r["probe[2].arrival_time"][-1]
    assert 0 < t1 < t2 < 2.5e-3, (t1, t2)
    peak1, peak2 = r["probe[1].peak_pressure"][-1], r["probe[2].peak_pressure"][-1]
    assert peak1 > peak2 > 1.1 * P0, (peak1, peak2)
    # Before its arrival time each probe sees ambient air.
    before = r["time"] < 0.9 * t1
    assert np.allclose(r["probe[1].pressure"][before], P0, rtol=1e-3)
    assert np.allclose(r["probe[2].pressure"][r["time"] < 0.9 * t2], P0, rtol=1e-3)
    assert np.all(np.isfinite(r["total_energy"]))
    assert any("charge_energy input" in m and "ignored" in m for s, m in log), log


@pytest.mark.parametrize("geometry", ["planar", "cylindrical", "spherical"])
def test_sedov_runs_in_every_geometry(fmu, enum, geometry):
    # E = 1 at rho0 = 1: the shock is at R = xi0 t^(2/(j+2)) (1.03 spherical at t = 1).
    r = run(fmu, scene=enum["scene"]["sedov"], solver=enum["riemann_solver"]["hll"], stop=1.0, interval=0.1,
            outputs=["total_energy", "probe[8].arrival_time", "probe[1].peak_pressure", "step_count"],
            start_values={"geometry": enum["geometry"][geometry], "charge_energy": 1.0, "particles": 100})
    # Automatic probes at k/8 of 0.9 R: the shock passed probe 8 before t = 1.
    assert 0 < r["probe[8].arrival_time"][-1] < 1.0
    assert r["total_energy"][0] >= 1.0, "the charge energy is deposited at initialisation"
    assert r["total_energy"][-1] == pytest.approx(r["total_energy"][0], rel=1e-12)
    assert r["probe[1].peak_pressure"][-1] > 0


def test_planar_scenes_refuse_a_radial_geometry(fmu, enum):
    log = []

    def logger(env, instance, status, category, message):
        log.append((status, message.decode()))

    with pytest.raises(FMICallException) as e:
        simulate_fmu(fmu, start_values={"geometry": enum["geometry"]["spherical"]}, stop_time=2e-5, output_interval=1e-5,
                     logger=logger)
    assert e.value.status == 3
    assert any("geometry = 3 (spherical) but scene charge is planar" in m for s, m in log if s >= 3), log


def test_free_air_tnt_negative_phase(fmu, enum):
    """The negative phase behind the blast at 1 and 2 m (1 kg TNT, the default scheme): the
    outputs exist, are consistent with each other and physically bounded (an underpressure
    cannot exceed the ambient pressure; the negative phase is longer and shallower than the
    positive one)."""
    fields = ("peak_pressure", "impulse", "arrival_time", "positive_duration", "peak_underpressure", "negative_impulse",
              "negative_duration")
    names = [f"probe[{k}].{f}" for k in (1, 2) for f in fields]
    r = run(fmu, scene=enum["scene"]["free_air"], stop=8e-3, interval=2e-4, outputs=names,
            start_values={"geometry": enum["geometry"]["spherical"], "charge.model": enum["charge.model"]["tnt"],
                          "charge.mass": 1.0, "probe[1].position": 1.0, "probe[2].position": 2.0, "particles": 20})
    for k in (1, 2):
        v = {f: r[f"probe[{k}].{f}"] for f in fields}
        under, neg_i, neg_d = v["peak_underpressure"][-1], v["negative_impulse"][-1], v["negative_duration"][-1]
        pos_d, peak = v["positive_duration"][-1], v["peak_pressure"][-1] - P0
        print(f"probe {k}: underpressure {under:.4g} Pa, negative impulse {neg_i:.4g} Pa s, duration {neg_d * 1e3:.3f} ms "
              f"(positive: {peak:.4g} Pa, {v['impulse'][-1]:.4g} Pa s, {pos_d * 1e3:.3f} ms)")
        assert 0 < under < P0 and under < peak, (k, under, peak)
        assert neg_d > pos_d > 0, (k, neg_d, pos_d)
        # Between a triangle (1/2) and a rectangle (1) of the same depth and length.
        assert 0.4 * under * neg_d < neg_i < under * neg_d, (k, neg_i, under, neg_d)
        # Before the positive phase ends there is no negative phase; the outputs only grow.
        started = v["negative_duration"] >= 0
        assert np.all(v["peak_underpressure"][~started] == 0) and np.all(v["negative_impulse"][~started] == 0)
        assert np.all(np.diff(v["negative_impulse"]) >= 0) and np.all(np.diff(v["peak_underpressure"]) >= 0)


# Kingery-Bulmash free-air curves (UFC 3-340-02) for 1 kg TNT at Z = 1, 2, 5, 10 m/kg^(1/3):
# peak overpressure (kPa), arrival time (ms), positive impulse (kPa ms).
KB = {1.0: (934.9, 0.532, 174.5), 2.0: (194.7, 1.944, 92.1), 5.0: (31.30, 8.995, 40.6), 10.0: (11.09, 22.72, 21.1)}
# The FMU's defaults (order 2, hllc, hybrid limiter, far spacing 0.000625, the charge
# detonated by the programmed burn) at particles = 20, measured (arrival threshold 0.1 % of
# p_a): peak / KB, arrival / KB and impulse / KB below.
MEASURED_PEAK = {1.0: 0.979, 2.0: 0.862, 5.0: 0.943, 10.0: 0.935}
MEASURED_ARRIVAL = {1.0: 0.976, 2.0: 1.019, 5.0: 1.010, 10.0: 1.003}
MEASURED_IMPULSE = {1.0: 0.699, 2.0: 0.780, 5.0: 0.804, 10.0: 0.784}


def test_free_air_tnt_against_kingery_bulmash(fmu, enum):
    radii = sorted(KB)
    names = [f"probe[{k}].{f}" for k in range(1, 5) for f in ("peak_pressure", "arrival_time", "impulse")]
    sv = {"geometry": enum["geometry"]["spherical"], "charge.model": enum["charge.model"]["tnt"], "charge.mass": 1.0,
          "particles": 20}
    sv.update({f"probe[{k + 1}].position": r for k, r in enumerate(radii)})
    r = run(fmu, scene=enum["scene"]["free_air"], stop=0.031, interval=1e-3, outputs=names, start_values=sv)
    for k, radius in enumerate(radii, start=1):
        p_kb, ta_kb, i_kb = KB[radius]
        peak = (r[f"probe[{k}].peak_pressure"][-1] - P0) / (p_kb * 1e3)
        arrival = r[f"probe[{k}].arrival_time"][-1] / (ta_kb * 1e-3)
        impulse = r[f"probe[{k}].impulse"][-1] / i_kb
        print(f"r = {radius} m: peak {peak:.3f}, arrival {arrival:.3f}, impulse {impulse:.3f} of Kingery-Bulmash")
        # The measured ratios within 3 % (1 % for the arrival), and the arrival within 3 % of
        # KB (issue 17's target; 2.4 % early at Z = 1, where at rest it was 4.3 % early).
        assert abs(peak / MEASURED_PEAK[radius] - 1) < 0.03, (radius, peak)
        # Issue 17's target, 10 % of KB, holds at Z = 1, 5, 10; not at Z = 2 (0.862; converged
        # about 0.88 there: docs/blast_validation.md).
        if radius != 2.0:
            assert abs(peak - 1) < 0.10, (radius, peak)
        assert abs(arrival / MEASURED_ARRIVAL[radius] - 1) < 0.01 and abs(arrival - 1) < 0.03, (radius, arrival)
        assert abs(impulse / MEASURED_IMPULSE[radius] - 1) < 0.03, (radius, impulse)


def _reference_at(name, radius):
    """(peak overpressure kPa, positive impulse kPa ms) at `radius` m from a summary of the
    independent code (docs/benchmarks/blast_reference/results, written by its run.sh)."""
    path = ROOT / "docs" / "benchmarks" / "blast_reference" / "results" / f"{name}_summary.txt"
    for line in path.read_text().splitlines():
        v = line.split()
        if not line.startswith("#") and float(v[0]) == radius:
            return float(v[1]), float(v[4])
    raise KeyError(radius)


def test_free_air_tnt_afterburn_strengthens_the_blast(fmu, enum):
    """charge.afterburn_energy = 0.25 E0 over 50-500 us: the probe at 2 m sees the peak and
    impulse ratios the independent Lagrangian code gives for that release (its committed
    summaries: x1.110 / x1.080; sphblast N = 10: x1.111 / x1.083), and the total energy
    grows by 0.25 E0 / rho0 = 1.0736 MJ; on sod it is an error naming it."""
    names = ["probe[1].peak_pressure", "probe[1].impulse", "total_energy"]
    # Released at rest, as in the reference's afterburn runs.
    sv = {"geometry": enum["geometry"]["spherical"], "charge.model": enum["charge.model"]["tnt"], "charge.mass": 1.0,
          "probe[1].position": 2.0, "particles": 10, "charge.programmed_burn": 0}
    window = {"charge.afterburn_start": 5e-5, "charge.afterburn_end": 5e-4}
    plain = run(fmu, scene=enum["scene"]["free_air"], stop=4e-3, interval=1e-3, outputs=names, start_values=sv)
    burnt = run(fmu, scene=enum["scene"]["free_air"], stop=4e-3, interval=1e-3, outputs=names,
                start_values=dict(sv, **window, **{"charge.afterburn_energy": 1.75e9}))
    peak = (burnt["probe[1].peak_pressure"][-1] - P0) / (plain["probe[1].peak_pressure"][-1] - P0)
    impulse = burnt["probe[1].impulse"][-1] / plain["probe[1].impulse"][-1]
    ref = {k: _reference_at(k, 2.0) for k in ("ab_1.75e9_5e-5_5e-4", "tnt_L2")}
    rp, ri = (ref["ab_1.75e9_5e-5_5e-4"][j] / ref["tnt_L2"][j] for j in (0, 1))
    print(f"afterburn 0.25 E0: peak at 2 m x{peak:.4f} (reference x{rp:.4f}), impulse x{impulse:.4f} (x{ri:.4f})")
    assert abs(peak / rp - 1) < 0.01 and abs(impulse / ri - 1) < 0.01, (peak, impulse, rp, ri)
    gained = burnt["total_energy"][-1] - plain["total_energy"][-1]
    assert gained == pytest.approx(1.75e9 / 1630.0, rel=1e-9)
    log = []

    def logger(env, instance, status, category, message):
        log.append((status, message.decode()))

    with pytest.raises(FMICallException) as e:
        simulate_fmu(fmu, start_values={"scene": enum["scene"]["sod"], "charge.afterburn_energy": 1e9, **window},
                     stop_time=1e-3, output_interval=1e-3, logger=logger)
    assert e.value.status == 3, "fmi2Error"
    errors = [m for s, m in log if s >= 3]
    assert any("charge.afterburn_energy = 1000000000 but only free_air with charge.model = tnt" in m for m in errors), errors
