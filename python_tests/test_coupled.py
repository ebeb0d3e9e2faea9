"""The coupled example (examples/coupled_blast_sdof.py, docs/coupled.md): SphBlast.fmu (1 kg
TNT, a wall at 5 m) and Sdof.fmu (a panel) exchanging wall_pressure -> pressure and
velocity -> wall_velocity, Jacobi at a fixed communication step, in fmpy, libcosim, ecos and
an FMU Container (FMU Manipulation Toolbox) stepped by fmpy.

At a coarse resolution (particles = 10) and to a stop time just past the positive phase:
the three masters give the same time series; the moving wall takes less impulse than the rigid
one; the gas's work on the wall equals the energy in the panel up to an error that falls with
the step (first order with Jacobi, second with fmpy's extrapolated coupling). -s prints the measured figures. ecos needs libtbb12 (see test_ecos.py): without it
its test is skipped, and says so, except where SPHBLAST_REQUIRE_ECOS is set."""

import os
import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "examples"))
import coupled_blast_sdof as cbs  # noqa: E402

OVERRIDES = {"blast.particles": 10}
H = 8e-6  # whole nanoseconds for libcosim down to h/8
STOP = 0.013  # the reflected positive phase at 5 m ends near 12.5 ms
COMPARED = ["blast.wall_pressure", "panel.displacement", "panel.velocity", "blast.wall_work"]


@pytest.fixture(scope="module")
def fmus(fmu, sdof_fmu):
    return {"blast": fmu, "panel": sdof_fmu}


@pytest.fixture(scope="module")
def ssp(fmus, tmp_path_factory):
    return cbs.write_ssp(tmp_path_factory.mktemp("ssp") / "blast_on_panel.ssp", OVERRIDES, fmus)


@pytest.fixture(scope="module")
def coupled(fmus):
    return cbs.run_fmpy(H, STOP, OVERRIDES, fmus=fmus)


def _rel_diff(a, b):
    """max |a - b| over max |a| of every compared series."""
    return {c: float(np.max(np.abs(a[c] - b[c])) / np.max(np.abs(a[c]))) for c in COMPARED}


def _agree(ref, got, master):
    d = _rel_diff(ref, got)
    print(f"{master} vs fmpy, max relative difference: " + ", ".join(f"{c} {v:.1e}" for c, v in d.items()))
    # libcosim's time is whole nanoseconds, ecos' a sum of steps, fmpy's k h: the same grid up
    # to round-off (test_libcosim.py, test_ecos.py), hence not bits.
    assert max(d.values()) <= 1e-9, d
    np.testing.assert_allclose(got["time"], ref["time"], rtol=1e-12)


def test_the_example_is_a_blast_that_yields_the_panel(coupled):
    s = cbs.summary(coupled)
    print(f"fmpy coupled: {s}")
    assert s["wall_peak_pressure"] > 1.5 * 101325.0, "the blast reached the wall"
    assert 1.5 < s["ductility"] < 10.0, "the panel yields, moderately"
    assert coupled["panel.velocity"].max() > 1.0, "the wall moves"
    # The connection: Sdof's pressure at t_{k+1} is SphBlast's wall pressure at t_k (Jacobi),
    # and the wall velocity SphBlast holds is Sdof's velocity one step before.
    np.testing.assert_array_equal(coupled["panel.pressure"][1:], coupled["blast.wall_pressure"][:-1])
    np.testing.assert_array_equal(coupled["blast.wall_velocity"][1:], coupled["panel.velocity"][:-1])


def test_libcosim_from_the_ssp_agrees_with_fmpy(coupled, ssp):
    pytest.importorskip("libcosimpy")
    _agree(coupled, cbs.run_libcosim(ssp, H, STOP), "libcosim")


def test_ecos_from_the_ssp_agrees_with_fmpy(coupled, ssp):
    try:
        import ecospy  # noqa: F401
    except (ImportError, OSError) as e:  # pragma: no cover - depends on the machine
        if os.environ.get("SPHBLAST_REQUIRE_ECOS"):
            raise
        pytest.skip(f"ecospy not usable here (install the system's libtbb12): {e}")
    _agree(coupled, cbs.run_ecos(ssp, H, STOP), "ecos")


def test_an_fmu_container_agrees_with_fmpy_to_the_bit(coupled, fmus, tmp_path):
    """The same system packed by the FMU Manipulation Toolbox's fmucontainer into one FMU, whose
    own C runtime (not fmpy) instantiates, initialises and steps SphBlast and Sdof, Jacobi at
    its step h, and which fmpy steps at h. Both masters hand the FMUs the same values at the
    same communication points k h, so every recorded output agrees bitwise (measured: max
    difference 0 in every column)."""
    container = cbs.write_container(tmp_path, H, OVERRIDES, fmus=fmus)
    got = cbs.run_fmucontainer(container, H, STOP)
    assert set(COMPARED) <= set(got)
    np.testing.assert_array_equal(got["time"], coupled["time"])
    for c in got:
        np.testing.assert_array_equal(got[c], coupled[c], err_msg=c)
    print(f"fmucontainer vs fmpy: {len(got) - 1} outputs over {len(got['time'])} steps, bitwise equal")


def test_the_moving_wall_takes_less_impulse_than_the_rigid_one(coupled, fmus):
    rigid = cbs.run_fmpy(H, STOP, OVERRIDES, rigid=True, fmus=fmus)
    c, r = cbs.summary(coupled), cbs.summary(rigid)
    print("coupled / rigid: " + ", ".join(f"{k} {c[k] / r[k]:.4f}" for k in c))
    assert np.all(rigid["blast.wall_velocity"] == 0.0) and rigid["blast.wall_work"][-1] == 0.0
    # The shock reaches a wall at rest in both, but its reflection builds up over a few
    # substeps (the smeared shock), while the panel starts to move: a peak overpressure lower by
    # 1 % (measured 0.990 at particles = 10, h = 8 us).
    p0 = cbs.parameters(OVERRIDES)["panel.ambient_pressure"]
    assert 0.97 < (c["wall_peak_pressure"] - p0) / (r["wall_peak_pressure"] - p0) < 1.0
    # The receding panel relieves the reflected pressure: less impulse, a smaller deflection
    # (measured 0.94 and 0.78).
    assert c["wall_impulse"] < 0.97 * r["wall_impulse"]
    assert c["max_displacement"] < 0.88 * r["max_displacement"]


def test_the_energy_balance_converges_with_the_step(fmus):
    """SphBlast's wall work (less the ambient's) times the area against Sdof's kinetic +
    strain + dissipated energy at h, h/2, h/4, h/8: first order (Jacobi holds each input over
    the step). Measured: mismatch 5.5e-3, 3.0e-3, 1.8e-3, 8.8e-4, orders 0.88, 0.75, 1.01."""
    rows = []
    for k in range(4):
        h = H / 2**k
        gas, panel = cbs.energy_balance(cbs.run_fmpy(h, STOP, OVERRIDES, fmus=fmus), OVERRIDES)
        rows.append((h, gas, panel, abs(gas - panel) / panel))
        print(f"h = {h:.3e} s: gas {gas:.9e} J, panel {panel:.9e} J, mismatch {rows[-1][3]:.3e}")
    err = np.array([r[3] for r in rows])
    order = np.log2(err[:-1] / err[1:])
    print(f"observed orders {np.round(order, 3)}")
    assert np.all(order > 0.6), order
    assert err[-1] < 1.5e-3, err


def test_the_extrapolated_coupling_balances_energy_at_second_order(fmus):
    """The same balance with fmpy's extrapolated coupling (each input held at its source's value
    extrapolated to the step's midpoint; SphBlast's step-mean wall_mean_pressure for the
    pressure) at h = 8 ... 0.5 us: second order, and within the 1e-6 asked for at a fine step.
    Measured at 8, 4, 2, 1 us: mismatch 1.05e-4, 1.92e-5, 3.89e-6, 8.70e-7 (orders 2.45, 2.30,
    2.16)."""
    err = []
    for k in range(5):
        h = H / 2**k
        gas, panel = cbs.energy_balance(cbs.run_fmpy(h, STOP, OVERRIDES, fmus=fmus, coupling="extrapolated"), OVERRIDES)
        err.append(abs(gas - panel) / panel)
        print(f"extrapolated, h = {h:.3e} s: gas {gas:.9e} J, panel {panel:.9e} J, mismatch {err[-1]:.3e}")
    err = np.array(err)
    order = np.log2(err[:-1] / err[1:])
    print(f"observed orders {np.round(order, 3)}")
    assert np.all(order > 1.8), order
    assert err[-1] < 1e-6, err
