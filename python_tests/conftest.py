"""Shared fixtures of the FMU tests: where the .fmu is, its variables, a run helper.

The FMU is built by `cargo fmu` into target/fmu/SphBlast.fmu (or set SPHBLAST_FMU); the
structure FMU into target/fmu/Sdof.fmu (or set SDOF_FMU).
Value references are read from the FMU's own modelDescription.xml, never hard-coded.
"""

import os
import pathlib
import sys

import pytest
from fmpy import read_model_description, simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

FMU = pathlib.Path(os.environ.get("SPHBLAST_FMU", ROOT / "target" / "fmu" / "SphBlast.fmu"))
BUILD_RECORD = FMU.with_suffix(".build.txt")
SDOF_FMU = pathlib.Path(os.environ.get("SDOF_FMU", ROOT / "target" / "fmu" / "Sdof.fmu"))
SDOF_BUILD_RECORD = SDOF_FMU.with_suffix(".build.txt")


def _check():
    if not FMU.is_file():
        pytest.exit(f"{FMU} not found: build it first with `cargo fmu`", returncode=1)


@pytest.fixture(scope="session")
def fmu():
    _check()
    return str(FMU)


@pytest.fixture(scope="session")
def sdof_fmu():
    """Path of Sdof.fmu (only the tests that use it fail when it is missing)."""
    if not SDOF_FMU.is_file():
        pytest.fail(f"{SDOF_FMU} not found: build it first with `cargo fmu`")
    return str(SDOF_FMU)


@pytest.fixture(scope="session")
def sdof_md(sdof_fmu):
    return read_model_description(sdof_fmu)


@pytest.fixture(scope="session")
def md():
    _check()
    return read_model_description(str(FMU))


@pytest.fixture(scope="session")
def vr(md):
    return {v.name: v.valueReference for v in md.modelVariables}


@pytest.fixture(scope="session")
def enum(md):
    """Enumeration item values: enum['scene']['sod'] -> int."""
    out = {}
    for v in md.modelVariables:
        if v.type == "Enumeration":
            out[v.name] = {it.name: int(it.value) for it in v.declaredType.items}
    return out


def probes(kind):
    return [f"probe[{k}].{kind}" for k in range(1, 9)]


def run(fmu, scene=None, solver=None, stop=None, interval=None, outputs=None, **kw):
    """simulate_fmu with enumerations given by name."""
    sv = dict(kw.pop("start_values", {}))
    if scene is not None:
        sv["scene"] = scene
    if solver is not None:
        sv["riemann_solver"] = solver
    return simulate_fmu(
        fmu,
        start_values=sv,
        stop_time=stop,
        output_interval=interval,
        output=outputs,
        **kw,
    )


class Slave:
    """An FMU2Slave with a Python logger that records (status, category, message)."""

    def __init__(self, fmu_path, md, name="sph", logging_on=True, unzipdir=None):
        from ctypes import byref
        from fmpy import calloc, extract, free
        from fmpy.fmi2 import (
            FMU2Slave,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )
        from fmpy.logging import addLoggerProxy

        self.log = []

        def logger(env, instance, status, category, message):
            self.log.append((status, category.decode(), message.decode()))

        self._logger = logger
        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(cb))
        self._cb = cb
        self.unzipdir = unzipdir or extract(fmu_path)
        self.s = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.s.instantiate(callbacks=cb, loggingOn=logging_on)

    def errors(self):
        return [m for (st, _, m) in self.log if st >= 3]

    def __getattr__(self, k):
        return getattr(self.s, k)


# Runs through the Integer twins of the Enumeration parameters (for libcosim and ecos, which
# ignore Enumerations): name -> (twin settings, the same case through the Enumerations, one
# communication step h). The items are read from the modelDescription.
TWIN_OUT = ["total_mass", "total_energy", "probe[1].pressure", "probe[8].peak_pressure", "interface_position"]


def twin_cases(enum):
    e = enum
    free_air = {"scene": e["scene"]["free_air"], "riemann_solver": e["riemann_solver"]["llf"],
                "geometry": e["geometry"]["spherical"], "charge.model": e["charge.model"]["tnt"]}
    sod = {"scene": e["scene"]["sod"], "riemann_solver": e["riemann_solver"]["exact"]}
    twin = {"scene": "scene_id", "riemann_solver": "riemann_solver_id", "geometry": "geometry_id",
            "charge.model": "charge_model_id"}
    return {
        "free_air_tnt_llf": ({twin[k]: v for k, v in free_air.items()} | {"particles": 10}, free_air | {"particles": 10}, 2e-4),
        "sod_exact": ({twin[k]: v for k, v in sod.items()} | {"particles": 100}, sod | {"particles": 100}, 0.1),
    }


def fmpy_twin_reference(fmu, enums, h):
    """fmpy's run of one step h through the Enumerations, with no stop time defined (as
    libcosim and ecos call fmi2SetupExperiment), so that the scene is sized alike."""
    return simulate_fmu(fmu, start_values=enums, stop_time=h, output_interval=h, set_stop_time=False,
                        output=TWIN_OUT + ["particle_count"])
