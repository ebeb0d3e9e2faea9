"""The command line and the FMU share their defaults: `sphblast run --scene charge` is the
FMU's default experiment (charge_energy 1e8 J/m2, stop time 3.5e-4 s, the 8 automatic probes).

The two runs are not bitwise equal: the FMU's substeps land on its communication points
(every 5 us), the command line's only on the end time. The probes' arrival times and peak
pressures of the two therefore agree to the time-stepping difference, not exactly; the
bounds below (ARRIVAL_TOL, PEAK_TOL) are about three times the differences measured at
100 particles/m.
"""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

from conftest import ROOT, run

CLI = pathlib.Path(os.environ.get("SPHBLAST_CLI", ROOT / "target" / "release" / "sphblast"))
N = 100
ARR = [f"probe[{k}].arrival_time" for k in range(1, 9)]
PEAK = [f"probe[{k}].peak_pressure" for k in range(1, 9)]


@pytest.fixture(scope="module")
def cli_summary():
    if not CLI.exists():
        pytest.fail(f"{CLI} not found: build it with `cargo build --release --bin sphblast`")
    out = subprocess.run([str(CLI), "run", "--scene", "charge", "--particles", str(N), "--summary-json", "-"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def test_cli_charge_defaults_are_the_fmu_start_values(fmu, cli_summary):
    from fmpy import read_model_description
    md = read_model_description(fmu)
    by = {v.name: v for v in md.modelVariables}
    s = cli_summary
    assert s["charge_energy"] == float(by["charge_energy"].start) == 1e8
    assert s["t_end"] == float(md.defaultExperiment.stopTime)
    for key, name in [("width", "charge.width"), ("tube_length", "tube.length"),
                      ("ambient_density", "ambient.density"), ("ambient_pressure", "ambient.pressure")]:
        assert s["charge"][key] == float(by[name].start), key
    assert s["cfl"] == float(by["cfl"].start) and s["gamma"] == float(by["gamma"].start)


def test_cli_and_fmu_probe_the_same_points_and_see_the_same_blast(fmu, cli_summary):
    r = run(fmu, outputs=ARR + PEAK, start_values={"particles": N})
    fmu_arrival = np.array([r[a][-1] for a in ARR])
    fmu_peak = np.array([r[p][-1] for p in PEAK])
    probes = cli_summary["probes"]
    assert len(probes) == 8
    w, length = 0.05, 2.5
    assert [p["position"] for p in probes] == [w + (k + 0.5) * (length - w) / 8 for k in range(8)]
    cli_arrival = np.array([p["arrival_time"] for p in probes])
    cli_peak = np.array([p["peak_overpressure"] for p in probes]) + 101325.0
    assert np.all(cli_arrival > 0) and np.all(fmu_arrival > 0)
    rel_t = np.abs(cli_arrival / fmu_arrival - 1)
    rel_p = np.abs(cli_peak / fmu_peak - 1)
    assert rel_t.max() < ARRIVAL_TOL, rel_t
    assert rel_p.max() < PEAK_TOL, rel_p


# Measured at N = 100: arrival times within 3.1e-3 (the farthest probe; the others within
# 1.6e-4), peak pressures within 1.6e-3. A 100 times smaller charge energy (the command line's
# old default) moves the arrivals by a factor of about 10.
ARRIVAL_TOL = 1e-2
PEAK_TOL = 5e-3


def test_sedov_with_its_charge_energy_set_is_the_cli_default_run(fmu):
    """sedov's geometry and resolution start as the scene's own defaults (geometry "default",
    particles -1), as on the command line; only the charge_energy input starts at the charge
    scene's value (docs/cli.md). Set it and the FMU builds the scene the command line runs by
    default, the same shells holding the same energy."""
    out = subprocess.run([str(CLI), "run", "--scene", "sedov", "--summary-json", "-"],
                         check=True, capture_output=True, text=True).stdout
    s = json.loads(out)
    assert s["geometry"] == "spherical"
    from fmpy import read_model_description
    md = read_model_description(fmu)
    items = {v.name: {i.name: int(i.value) for i in v.declaredType.items}
             for v in md.modelVariables if v.declaredType is not None and v.type == "Enumeration"}
    r = run(fmu, scene=items["scene"]["sedov"], stop=s["t_end"], interval=s["t_end"] / 2,
            outputs=["total_energy", "particle_count"], start_values={"charge_energy": s["charge_energy"]})
    assert int(r["particle_count"][0]) == s["particle_count"]
    # The gas's own energy is p0 = 1e-6 E/R^3 over 1.25^3 of the shock sphere's volume: ~1e-5 E.
    assert abs(r["total_energy"][-1] / s["charge_energy"] - 1) < 1e-4, r["total_energy"][-1]
    # The charge scene's start value (1e8) would put the energy 1e8 times higher.
    assert s["charge_energy"] == 1.0
