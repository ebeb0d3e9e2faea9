"""The .fmu is valid (fmpy's XSD and semantic checks), its interface is the issue's, and its
binary exports only fmi2* symbols and needs an old enough glibc."""

import os
import re
import subprocess
import sys
import tempfile
import zipfile

import pytest
from fmpy import dump, supported_platforms
from fmpy.validation import validate_fmu

from conftest import BUILD_RECORD


def test_validate_fmu_reports_no_problem(fmu):
    problems = validate_fmu(fmu)
    assert problems == []


def test_dump_and_capabilities(fmu, md, capsys):
    dump(fmu)
    assert "SphBlast" in capsys.readouterr().out
    cs = md.coSimulation
    assert cs.modelIdentifier == "SphBlast"
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.needsExecutionTool
    assert not cs.canBeInstantiatedOnlyOncePerProcess
    assert md.modelExchange is None
    assert float(md.defaultExperiment.stopTime) > 0


def test_interface_names_and_unique_value_references(md):
    names = [v.name for v in md.modelVariables]
    vrs = [v.valueReference for v in md.modelVariables]
    assert len(set(vrs)) == len(vrs), "validate_fmu does not check duplicate VRs in FMI 2.0"
    want = [
        "scene", "riemann_solver", "mode", "particles", "cfl", "gamma",
        "left.density", "left.velocity", "left.pressure",
        "right.density", "right.velocity", "right.pressure", "diaphragm_position",
        "charge.width", "ambient.density", "ambient.pressure", "tube.length",
        "charge_energy", "total_mass", "total_momentum", "total_energy",
        "interface_position", "particle_count", "step_count", "clipped_pairs", "threads",
        "geometry", "charge.model", "charge.mass", "charge.radius",
    ]
    for k in range(1, 9):
        want.append(f"probe[{k}].position")
        want += [f"probe[{k}].{f}" for f in ("pressure", "density", "velocity", "peak_pressure", "impulse", "arrival_time", "positive_duration")]
    missing = [w for w in want if w not in names]
    assert missing == []
    by = {v.name: v for v in md.modelVariables}
    # Probe outputs: VR = 1000 + 10 k + field, fields appended (earlier VRs unchanged).
    fields = ("pressure", "density", "velocity", "peak_pressure", "impulse", "arrival_time", "positive_duration")
    for k in range(1, 9):
        assert [by[f"probe[{k}].{f}"].valueReference for f in fields] == [1000 + 10 * k + j for j in range(7)]
        assert by[f"probe[{k}].positive_duration"].unit == "s"
    assert by["charge_energy"].causality == "input"
    assert float(by["charge_energy"].start) == 1e8
    assert by["scene"].type == "Enumeration"
    items = [it.name for it in by["scene"].declaredType.items]
    # New scenes are appended, so the values of the earlier ones never change.
    assert items == [
        "sod", "sjogreen", "blast_left", "blast_right", "collision", "woodward_colella", "riemann", "charge",
        "leblanc", "vacuum", "noh", "blast_1e10", "mach100", "sedov", "free_air",
    ]
    # New solvers are appended too (hllc: 4).
    assert [it.name for it in by["riemann_solver"].declaredType.items] == ["llf", "hll", "exact", "hllc"]
    assert [it.name for it in by["mode"].declaredType.items] == ["corrected", "paper"]
    # The item values of planar, cylindrical, spherical never change; "default" (0, the start
    # value) is each scene's own geometry, as on the command line.
    assert [(it.name, int(it.value)) for it in by["geometry"].declaredType.items] == [
        ("default", 0), ("planar", 1), ("cylindrical", 2), ("spherical", 3)]
    assert by["geometry"].start == "0"
    # -1: each scene's own resolution, as on the command line.
    assert (by["particles"].start, by["particles"].min) == ("-1", "-1")
    assert [it.name for it in by["charge.model"].declaredType.items] == ["balloon", "tnt"]
    assert "J (spherical), J/m (cylindrical), J/m2 (planar" in by["charge_energy"].description
    for v in md.modelVariables:
        if v.causality == "output":
            assert v.initial == "calculated"
    outs = [u.variable.name for u in md.outputs]
    assert len(outs) == sum(v.causality == "output" for v in md.modelVariables)
    assert all(u.dependencies == [] for u in md.outputs), "no direct feedthrough"
    assert len(md.initialUnknowns) == len(outs)


def _so(fmu, tmp):
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
        assert "binaries/linux64/SphBlast.so" in names
        assert "modelDescription.xml" in names
        assert all("\\" not in n for n in names)
        z.extract("binaries/linux64/SphBlast.so", tmp)
    return f"{tmp}/binaries/linux64/SphBlast.so"


@pytest.mark.parametrize("which", ["fmu", "sdof_fmu"])
def test_the_documentation_has_its_index_html(which, request):
    # FMI 2.0 section 2.3: documentation/index.html is the entry point of the documentation.
    path = request.getfixturevalue(which)
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        assert "documentation/index.html" in names and "documentation/variables.md" in names
        html = z.read("documentation/index.html").decode()
        md = z.read("documentation/variables.md").decode()
    assert html.startswith("<!DOCTYPE html>") and 'href="variables.md"' in html
    # Every variable row of the table is in the page (escaped).
    first = next(line for line in md.splitlines() if line.startswith("| ") and "---" not in line)
    escaped = first.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;").replace("'", "&apos;")
    assert escaped in html


def test_only_fmi2_symbols_are_exported(fmu):
    with tempfile.TemporaryDirectory() as tmp:
        so = _so(fmu, tmp)
        out = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True).stdout
    syms = [line.split()[-1] for line in out.splitlines() if line.strip()]
    others = [s for s in syms if not s.startswith("fmi2")]
    assert others == []
    assert len(syms) == 44


def test_platforms_include_win64(fmu):
    """binaries/win64/SphBlast.dll next to the .so (docs/windows.md); fmu/tests/win64.rs checks
    the DLL itself. A .fmu built without it (cargo fmu warned) skips here, unless
    SPHBLAST_REQUIRE_WIN64=1 (scripts/test.sh)."""
    platforms = supported_platforms(fmu)
    assert "linux64" in platforms
    if "win64" not in platforms and os.environ.get("SPHBLAST_REQUIRE_WIN64") != "1":
        pytest.skip(f"the .fmu has no win64 binary (platforms {platforms}): see cargo fmu's warning")
    assert "win64" in platforms, platforms
    with zipfile.ZipFile(fmu) as z:
        assert "binaries/win64/SphBlast.dll" in z.namelist()


def test_glibc_requirement(fmu):
    with tempfile.TemporaryDirectory() as tmp:
        so = _so(fmu, tmp)
        out = subprocess.run(["objdump", "-T", so], capture_output=True, text=True, check=True).stdout
        needed = subprocess.run(["objdump", "-p", so], capture_output=True, text=True, check=True).stdout
    versions = sorted({tuple(int(x) for x in m.group(1).split(".")) for m in re.finditer(r"GLIBC_([0-9.]+)", out)})
    highest = versions[-1]
    libs = sorted(re.findall(r"NEEDED\s+(\S+)", needed))
    print(f"highest GLIBC symbol version: {'.'.join(map(str, highest))}; NEEDED: {libs}")
    # Only the C runtime: no libgfortran, libpython, libstdc++ (FMPy#348, PyFMI#222).
    assert all(re.match(r"(libc|libm|libdl|libpthread|librt|libgcc_s|ld-linux.*)\.so", l) for l in libs), libs
    record = BUILD_RECORD.read_text() if BUILD_RECORD.is_file() else ""
    if "zigbuild" not in record:
        pytest.skip(f"native build (not cargo-zigbuild): needs GLIBC_{'.'.join(map(str, highest))}; run scripts/fmu_env.sh cargo fmu")
    assert highest <= (2, 17)


def _toolbox_check(path):
    """The FMU Manipulation Toolbox's checker (`fmutool -input F -check`: the FMI 2.0 XSD and
    its semantic rules, a second implementation besides fmpy's): its log lines."""
    done = subprocess.run(
        [sys.executable, "-m", "fmu_manipulation_toolbox.cli.fmutool", "-input", str(path), "-check"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    return (done.stdout + done.stderr).splitlines()


@pytest.mark.parametrize("which", ["fmu", "sdof_fmu"])
def test_the_fmu_manipulation_toolbox_checker_finds_nothing(which, request):
    log = _toolbox_check(request.getfixturevalue(which))
    bad = [line for line in log if line.startswith(("ERROR", "CRITICAL", "WARNING"))]
    assert bad == [], "\n".join(log)
    assert any("compliant with FMI-2.0" in line for line in log), "\n".join(log)
    assert any("No semantic error" in line for line in log), "\n".join(log)


def test_the_toolbox_checker_sees_a_broken_description(sdof_fmu, tmp_path):
    """The negative control of the check above: the same Sdof.fmu without its guid attribute."""
    broken = tmp_path / "broken.fmu"
    with zipfile.ZipFile(sdof_fmu) as src, zipfile.ZipFile(broken, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "modelDescription.xml":
                data = re.sub(rb' guid="[^"]*"', b"", data, count=1)
            dst.writestr(item, data)
    log = _toolbox_check(broken)
    assert any(line.startswith("ERROR") for line in log), "\n".join(log)
