"""ecos (NTNU's co-simulation engine, through ecospy) runs SphBlast.fmu and gets the same
outputs as fmpy, with a parameter set; its reset (fmi2Reset) and a second run give them again.

ecospy needs the system's libtbb12 (scripts/test.sh installs it); without it these tests are
skipped, and say so, except where SPHBLAST_REQUIRE_ECOS is set (scripts/test.sh sets it once
libtbb12 is there, so in the README's test command and CI), where they fail."""

import os

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import probes

try:
    import ecospy  # noqa: F401  (loads the engine's shared library, which needs libtbb12)
    from ecospy import EcosSimulation, EcosSimulationStructure
except (ImportError, OSError) as e:  # pragma: no cover - depends on the machine
    if os.environ.get("SPHBLAST_REQUIRE_ECOS"):
        raise  # scripts/test.sh installed libtbb12: there the test must run
    pytest.skip(f"ecospy not usable here (install the system's libtbb12): {e}", allow_module_level=True)

OUT = probes("pressure") + probes("peak_pressure") + probes("impulse") + ["total_energy"]
H = 5e-6
STEPS = 40


def ecos_run(fmu, particles):
    ss = EcosSimulationStructure()
    ss.add_model("a", fmu)
    ss.add_parameter_set("initial", {"a::particles": particles})
    sim = EcosSimulation(structure=ss, step_size=H)
    sim.init(parameter_set="initial")
    return sim


def test_ecos_gives_the_same_outputs_as_fmpy_and_after_a_reset(fmu):
    sim = ecos_run(fmu, 200)
    sim.step(STEPS)
    got = [sim.get_real(f"a::{n}") for n in OUT]
    assert sim.get_integer("a::particles") == 200
    ref = simulate_fmu(fmu, stop_time=STEPS * H, output_interval=H, output=OUT, start_values={"particles": 200})
    # ecos accumulates its time (n additions of h) where fmpy computes n * h: the same grid up
    # to round-off, hence rtol instead of bits.
    np.testing.assert_allclose(got, [ref[n][-1] for n in OUT], rtol=1e-9)
    assert max(got[:8]) > 1e6, "the blast reached a probe"
    # fmi2Reset, the same parameter set, the same steps: the same outputs.
    sim.reset()
    sim.init(parameter_set="initial")
    sim.step(STEPS)
    again = [sim.get_real(f"a::{n}") for n in OUT]
    np.testing.assert_allclose(again, got, rtol=1e-9)
    sim.terminate()


@pytest.mark.parametrize("case", ["free_air_tnt_llf", "sod_exact"])
def test_ecos_selects_scene_and_solver_through_the_integer_twins(fmu, enum, case):
    """ecos ignores Enumerations; the Integer twins in a parameter set select the same case,
    bitwise equal to fmpy's run through the Enumerations (one communication step from 0)."""
    from conftest import TWIN_OUT, fmpy_twin_reference, twin_cases

    twins, enums, h = twin_cases(enum)[case]
    ss = EcosSimulationStructure()
    ss.add_model("a", fmu)
    ss.add_parameter_set("initial", {f"a::{k}": v for k, v in twins.items()})
    sim = EcosSimulation(structure=ss, step_size=h)
    sim.init(parameter_set="initial")
    sim.step(1)
    got = [sim.get_real(f"a::{n}") for n in TWIN_OUT]
    count = sim.get_integer("a::particle_count")
    assert sim.get_integer("a::scene_id") == twins["scene_id"]
    sim.terminate()
    ref = fmpy_twin_reference(fmu, enums, h)
    assert got == [float(ref[n][-1]) for n in TWIN_OUT]
    assert count == ref["particle_count"][-1]
