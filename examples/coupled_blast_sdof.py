"""A blast on a panel: SphBlast.fmu coupled to Sdof.fmu in fmpy, libcosim, ecos and an FMU Container.

The system is examples/coupled/SystemStructure.ssd (SSP 1.0): SphBlast (scene free_air, 1 kg
TNT, a wall at 5 m) and Sdof (a 1 m2 elastic-plastic panel), connected
``blast.wall_pressure -> panel.pressure`` and ``panel.velocity -> blast.wall_velocity``.
Every master runs it with the same fixed communication step h and the Jacobi scheme (what
libcosim's and ecos' fixed-step algorithms do): over the step from t_k to t_k + h each FMU
holds the other's outputs at t_k. The fmpy master reads the parameter values from the .ssd and
drives the two FMUs of target/fmu with FMU2Slave; libcosim and ecos load the .ssp archive that
``write_ssp`` packs (the .ssd with the FMUs under resources/). The FMU Manipulation Toolbox's
fmucontainer packs the same system, from a JSON description written from the .ssd
(``write_container``), into one co-simulation FMU whose C runtime steps the two; fmpy steps
that container.

    python examples/coupled_blast_sdof.py                      fmpy, coupled and rigid: CSV, PNG, figures
    python examples/coupled_blast_sdof.py --master libcosim    the same system in libcosim (or ecos, fmucontainer)
    python examples/coupled_blast_sdof.py --write-ssp F.ssp    only pack the archive
    python examples/coupled_blast_sdof.py --step 8e-6 --energy-table 5   the energy balance at h, h/2, ...
    python examples/coupled_blast_sdof.py --coupling extrapolated ...    inputs extrapolated to each step's midpoint

See docs/coupled.md for the physics, the figures and the energy balance.
"""

import argparse
import math
import pathlib
import xml.etree.ElementTree as ET
import zipfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
SSD = ROOT / "examples" / "coupled" / "SystemStructure.ssd"
FMU_DIR = ROOT / "target" / "fmu"
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
# Recorded at every communication point (component, variable).
OUTPUTS = [
    ("blast", "wall_pressure"),
    ("blast", "wall_mean_pressure"),
    ("blast", "wall_velocity"),
    ("blast", "wall_position"),
    ("blast", "wall_work"),
    ("blast", "wall_impulse"),
    ("blast", "wall_peak_pressure"),
    ("blast", "wall_arrival_time"),
    ("panel", "pressure"),
    ("panel", "displacement"),
    ("panel", "velocity"),
    ("panel", "resistance"),
    ("panel", "max_displacement"),
    ("panel", "ductility"),
    ("panel", "kinetic_energy"),
    ("panel", "strain_energy"),
    ("panel", "dissipated_energy"),
    ("panel", "external_work"),
]
COLUMNS = [f"{c}.{v}" for c, v in OUTPUTS]


def read_ssd(ssd=SSD):
    """The system of an .ssd: ({component: (source, {parameter: value})}, [(from, to)]) with
    values typed as in the file (ssv:Integer -> int, ssv:Real -> float) and connections as
    ("component.variable", "component.variable")."""
    root = ET.parse(ssd).getroot()
    comps = {}
    for c in root.iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
        params = {}
        for p in c.iterfind(".//ssv:Parameter", NS):
            (v,) = list(p)
            kind = v.tag.split("}")[1]
            params[p.get("name")] = int(v.get("value")) if kind == "Integer" else float(v.get("value"))
        comps[c.get("name")] = (c.get("source"), params)
    conns = [
        (f"{e.get('startElement')}.{e.get('startConnector')}", f"{e.get('endElement')}.{e.get('endConnector')}")
        for e in root.iterfind("ssd:System/ssd:Connections/ssd:Connection", NS)
    ]
    return comps, conns


def parameters(overrides=None, ssd=SSD):
    """{"component.parameter": value} of the .ssd, with `overrides` applied (same keys)."""
    comps, _ = read_ssd(ssd)
    out = {f"{c}.{k}": v for c, (_, ps) in comps.items() for k, v in ps.items()}
    for k, v in (overrides or {}).items():
        if k not in out and k.split(".", 1)[0] not in comps:
            raise KeyError(f"{k}: no such component")
        out[k] = v
    return out


def _ssd_with(overrides, ssd=SSD):
    """The .ssd text with `overrides` ({"component.parameter": value}) in its parameter sets."""
    tree = ET.parse(ssd)
    for c in tree.getroot().iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
        pars = c.find(".//ssv:Parameters", NS)
        for key, value in (overrides or {}).items():
            comp, name = key.split(".", 1)
            if comp != c.get("name"):
                continue
            p = next((p for p in pars if p.get("name") == name), None)
            if p is None:
                p = ET.SubElement(pars, f"{{{NS['ssv']}}}Parameter", name=name)
                ET.SubElement(p, f"{{{NS['ssv']}}}{'Integer' if isinstance(value, int) else 'Real'}")
            list(p)[0].set("value", repr(value))
    for prefix, uri in NS.items():
        ET.register_namespace(prefix, uri)
    ET.register_namespace("ssc", "http://ssp-standard.org/SSP1/SystemStructureCommon")
    return ET.tostring(tree.getroot(), encoding="unicode", xml_declaration=True)


def fmu_paths(fmus=None, ssd=SSD):
    """{component: .fmu path}: `fmus` where given, else target/fmu/ and the source's file name."""
    comps, _ = read_ssd(ssd)
    return {c: str((fmus or {}).get(c) or FMU_DIR / pathlib.PurePosixPath(src).name) for c, (src, _) in comps.items()}


def write_ssp(path, overrides=None, fmus=None, ssd=SSD):
    """Pack the .ssd (with `overrides`) and the FMUs (`fmu_paths(fmus)`) into the .ssp archive
    `path`; returns its path."""
    comps, _ = read_ssd(ssd)
    paths = fmu_paths(fmus, ssd)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", _ssd_with(overrides, ssd))
        for name, (source, _) in comps.items():
            z.write(paths[name], source)
    return str(path)


# Outputs whose step mean a master can read instead: the mean over the last communication step
# (centred at its midpoint) of the output, which the FMU integrates over its substeps.
STEP_MEAN = {"blast.wall_pressure": "blast.wall_mean_pressure"}


def run_fmpy(h, stop, overrides=None, rigid=False, fmus=None, ssd=SSD, coupling="jacobi"):
    """The system in fmpy (FMU2Slave) with step h to `stop`; rigid: the wall_velocity
    connection is left out (the wall stays at its standoff). Returns {"time": t_1..t_n,
    column: values}.

    coupling "jacobi": over the step from t_k each FMU holds the other's outputs at t_k (what
    libcosim and ecos do; first order in h). "extrapolated": each input holds the value its
    source is extrapolated to at the step's midpoint t_k + h/2, linearly from the last two
    communication points: x_k + (x_k - x_{k-1})/2 for a point output, 2 m_k - m_{k-1} for a
    step mean m (STEP_MEAN, centred at t_k - h/2); the first step holds x_0. The inputs are then
    second-order accurate over each step, and so is the exchange of energy."""
    if coupling not in ("jacobi", "extrapolated"):
        raise ValueError(f"coupling = {coupling!r}: expected 'jacobi' or 'extrapolated'")
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    _, conns = read_ssd(ssd)
    params = parameters(overrides, ssd)
    if rigid:
        conns = [c for c in conns if c[1] != "blast.wall_velocity"]
    slaves, vrs, types = {}, {}, {}
    for name, fmu in fmu_paths(fmus, ssd).items():
        md = read_model_description(fmu)
        s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        for v in md.modelVariables:
            vrs[f"{name}.{v.name}"] = v.valueReference
            types[f"{name}.{v.name}"] = v.type
        slaves[name] = s
    for key, value in params.items():
        comp = slaves[key.split(".", 1)[0]]
        if types[key] == "Real":
            comp.setReal([vrs[key]], [float(value)])
        else:
            comp.setInteger([vrs[key]], [int(value)])
    for s in slaves.values():
        s.enterInitializationMode()
    for s in slaves.values():
        s.exitInitializationMode()

    def get(key):
        return slaves[key.split(".", 1)[0]].getReal([vrs[key]])[0]

    n = int(round(stop / h))
    rec = np.empty((n, len(COLUMNS)))
    extrapolate = coupling == "extrapolated"
    sources = [STEP_MEAN.get(src, src) if extrapolate else src for src, _ in conns]
    previous = None
    for k in range(n):
        values = [get(src) for src in sources]  # every output at t_k first
        held = values
        if extrapolate and previous is not None:
            held = [2 * x - y if src in STEP_MEAN.values() else x + 0.5 * (x - y) for src, x, y in zip(sources, values, previous)]
        previous = values
        for (_, dst), x in zip(conns, held):
            slaves[dst.split(".", 1)[0]].setReal([vrs[dst]], [x])
        for s in slaves.values():
            s.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        rec[k] = [get(c) for c in COLUMNS]
    for s in slaves.values():
        s.terminate()
        s.freeInstance()
    return {"time": h * np.arange(1, n + 1), **{c: rec[:, i] for i, c in enumerate(COLUMNS)}}


def run_libcosim(ssp, h, stop):
    """The .ssp archive in libcosim (libcosimpy), its fixed-step algorithm at step h."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    h_ns = int(round(h * 1e9))
    assert abs(h_ns - h * 1e9) < 1e-6 * h_ns, "libcosim's steps are whole nanoseconds"
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=h_ns)
    idx = {i.name.decode(): i.index for i in ex.slave_infos()}
    vrs = {f"{c}.{v.name.decode()}": v.reference for c, i in idx.items() for v in ex.slave_variables(i)}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    n = int(round(stop / h))
    rec = np.empty((n, len(COLUMNS)))
    for k in range(n):
        assert ex.step(), f"libcosim step {k} failed"
        rec[k] = [obs.last_real_values(idx[c], [vrs[f"{c}.{v}"]])[0] for c, v in OUTPUTS]
    return {"time": h * np.arange(1, n + 1), **{c: rec[:, i] for i, c in enumerate(COLUMNS)}}


def run_ecos(ssp, h, stop):
    """The .ssp archive in ecos (ecospy), its fixed step h, parameter set "initial"."""
    from ecospy import EcosSimulation

    sim = EcosSimulation(ssp_path=str(ssp), step_size=h)
    sim.init(parameter_set="initial")
    n = int(round(stop / h))
    rec = np.empty((n, len(COLUMNS)))
    for k in range(n):
        sim.step(1)
        rec[k] = [sim.get_real(f"{c}::{v}") for c, v in OUTPUTS]
    sim.terminate()
    return {"time": h * np.arange(1, n + 1), **{c: rec[:, i] for i, c in enumerate(COLUMNS)}}


def container_description(h, overrides=None, rigid=False, ssd=SSD):
    """The system as an FMU Container description (FMU Manipulation Toolbox, JSON): the two
    FMUs under their component names (blast.fmu, panel.fmu), the .ssd's connections as links
    (rigid: without the wall_velocity one), its parameter values as start values, and every
    recorded variable of OUTPUTS exposed as "component.variable". The container's own step is h
    and its default (parallel) schedule is Jacobi: each embedded FMU holds the other's outputs
    of the start of the step, as in `run_fmpy`."""
    comps, conns = read_ssd(ssd)
    if rigid:
        conns = [c for c in conns if c[1] != "blast.wall_velocity"]

    def port(key):
        comp, var = key.split(".", 1)
        return [f"{comp}.fmu", var]

    return {
        "name": "blast_on_panel.fmu",
        "step_size": h,
        "auto_link": False,
        "auto_input": False,
        "auto_output": False,
        "auto_parameter": False,
        "fmu": [f"{c}.fmu" for c in comps],
        "link": [port(src) + port(dst) for src, dst in conns],
        "start": [port(k) + [repr(v)] for k, v in parameters(overrides, ssd).items()],
        "output": [[f"{c}.fmu", v, container_port(c, v)] for c, v in container_outputs(ssd)],
    }


def container_outputs(ssd=SSD):
    """The (component, variable) of OUTPUTS that a container can expose: its embedded FMUs'
    outputs (an input, the end of a connection, is not a port the container may publish)."""
    ends = {dst for _, dst in read_ssd(ssd)[1]}
    return [(c, v) for c, v in OUTPUTS if f"{c}.{v}" not in ends]


def container_port(comp, var):
    """The container's name of an exposed output: "blast_wall_pressure" for blast.wall_pressure
    (the container itself names the local variable of a link "blast.wall_pressure")."""
    return f"{comp}_{var}"


def write_container(directory, h, overrides=None, rigid=False, fmus=None, ssd=SSD):
    """Build the system as one FMU Container (`container_description`) in `directory` with the
    toolbox's fmucontainer command; returns the container .fmu's path. The container is a
    co-simulation FMU whose own C runtime instantiates, initialises and steps the two FMUs."""
    import json
    import shutil
    import subprocess
    import sys

    d = pathlib.Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    for comp, path in fmu_paths(fmus, ssd).items():
        shutil.copyfile(path, d / f"{comp}.fmu")
    desc = d / "blast_on_panel.json"
    desc.write_text(json.dumps(container_description(h, overrides, rigid, ssd), indent=1))
    cmd = [sys.executable, "-m", "fmu_manipulation_toolbox.cli.fmucontainer", "-container", desc.name, "-fmu-directory", str(d)]
    done = subprocess.run(cmd, cwd=d, capture_output=True, text=True)
    fmu = d / "blast_on_panel.fmu"
    if done.returncode != 0 or not fmu.exists():
        raise RuntimeError(f"fmucontainer failed ({done.returncode}):\n{done.stdout}{done.stderr}")
    return str(fmu)


def run_fmucontainer(container, h, stop):
    """The FMU Container `container` (`write_container`, built with the same h) stepped by
    fmpy at h to `stop`: one doStep of the container is one step of its embedded FMUs. Returns
    the columns of `container_outputs` (not the connected inputs) and "time"."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(container)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(container), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="system")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    n = int(round(stop / h))
    ports = container_outputs()
    columns = [f"{c}.{v}" for c, v in ports]
    refs = [vr[container_port(c, v)] for c, v in ports]
    rec = np.empty((n, len(columns)))
    for k in range(n):
        s.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        rec[k] = s.getReal(refs)
    s.terminate()
    s.freeInstance()
    return {"time": h * np.arange(1, n + 1), **{c: rec[:, i] for i, c in enumerate(columns)}}


def energy_balance(r, overrides=None):
    """(work of the gas on the panel, energy in the panel) in J at the end of run r. The gas
    side is SphBlast's wall work (J/m2, absolute face pressure times wall displacement) times
    the panel area, less the ambient pressure's work behind the panel, p0 A (wall_position -
    standoff), since Sdof is loaded by the overpressure; the panel side is Sdof's kinetic +
    strain + dissipated energy."""
    p = parameters(overrides)
    area, p0, standoff = p["panel.area"], p["panel.ambient_pressure"], p["blast.wall.standoff"]
    gas = area * (r["blast.wall_work"][-1] - p0 * (r["blast.wall_position"][-1] - standoff))
    panel = r["panel.kinetic_energy"][-1] + r["panel.strain_energy"][-1] + r["panel.dissipated_energy"][-1]
    return gas, panel


def summary(r):
    """The answers of a run: peak displacement (m), ductility, wall impulse (Pa s), peak wall
    pressure (Pa)."""
    return {
        "max_displacement": r["panel.max_displacement"][-1],
        "ductility": r["panel.ductility"][-1],
        "wall_impulse": r["blast.wall_impulse"][-1],
        "wall_peak_pressure": r["blast.wall_peak_pressure"][-1],
    }


def write_csv(path, r):
    cols = ["time"] + [c for c in COLUMNS if c in r]
    np.savetxt(path, np.column_stack([r[c] for c in cols]), delimiter=",", header=",".join(cols), comments="", fmt="%.17g")


def plot(path, coupled, rigid, title, p0):
    """Wall overpressure (over p0) and panel displacement against time, coupled and rigid."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for r, label, style in ((rigid, "rigid wall (wall_velocity = 0)", "--"), (coupled, "coupled", "-")):
        t = 1e3 * r["time"]
        a.plot(t, 1e-3 * (r["blast.wall_pressure"] - p0), style, label=label)
        b.plot(t, 1e3 * r["panel.displacement"], style, label=label)
    arrival = coupled["blast.wall_arrival_time"][-1]
    if arrival > 0:  # from just before the blast arrives
        b.set_xlim(1e3 * arrival - 0.5, 1e3 * coupled["time"][-1])
    a.set_ylabel("wall overpressure (kPa)")
    b.set_ylabel("panel displacement (mm)")
    b.set_xlabel("time (ms)")
    a.set_title(title)
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def energy_table(h, levels, stop, overrides=None, fmus=None, coupling="jacobi"):
    """Markdown rows of the energy balance at steps h, h/2, ... (`levels` of them), fmpy."""
    rows = ["| h (us) | gas on the panel (J) | in the panel (J) | mismatch | order |", "|---|---|---|---|---|"]
    prev = None
    for k in range(levels):
        step = h / 2**k
        gas, panel = energy_balance(run_fmpy(step, stop, overrides, fmus=fmus, coupling=coupling), overrides)
        err = (gas - panel) / panel
        order = f"{np.log2(prev / abs(err)):.2f}" if prev else ""
        rows.append(f"| {step * 1e6:g} | {gas:.6f} | {panel:.6f} | {err:+.3e} | {order} |")
        print(rows[-1], flush=True)
        prev = abs(err)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--master", choices=["fmpy", "libcosim", "ecos", "fmucontainer"], default="fmpy")
    ap.add_argument("--step", type=float, default=5e-6, help="communication step h in s (default 5e-6)")
    ap.add_argument("--stop", type=float, default=None, help="stop time in s (default: the .ssd's)")
    ap.add_argument("--set", action="append", default=[], metavar="COMP.VAR=VALUE", help="override a parameter of the .ssd")
    ap.add_argument("--out", default=str(ROOT / "target" / "coupled"), help="directory of the CSV, PNG and .ssp")
    ap.add_argument("--png", help="the plot's path (default: in --out)")
    ap.add_argument("--write-ssp", metavar="FILE", help="only write the .ssp archive")
    ap.add_argument("--energy-table", type=int, metavar="LEVELS", help="only print the energy balance at h, h/2, ... (fmpy)")
    ap.add_argument(
        "--coupling",
        choices=["jacobi", "extrapolated"],
        default="jacobi",
        help="fmpy's coupling: jacobi (hold the outputs of t_k, as libcosim and ecos do) or extrapolated (hold the values extrapolated to the step's midpoint: second order)",
    )
    a = ap.parse_args()
    from fmpy import read_model_description

    types = {f"{c}.{v.name}": v.type for c, f in fmu_paths().items() for v in read_model_description(f).modelVariables}
    overrides = {}
    for s in a.set:
        k, v = s.split("=", 1)
        if k not in types:
            ap.error(f"--set {s}: no variable {k}")
        overrides[k] = float(v) if types[k] == "Real" else int(v)
    if a.write_ssp:
        print(write_ssp(a.write_ssp, overrides))
        return
    stop = a.stop or float(ET.parse(SSD).getroot().find("ssd:DefaultExperiment", NS).get("stopTime"))
    if a.energy_table:
        energy_table(a.step, a.energy_table, stop, overrides, coupling=a.coupling)
        return
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    if a.coupling != "jacobi" and a.master != "fmpy":
        ap.error(f"--coupling {a.coupling}: only the fmpy master extrapolates (libcosim, ecos and the FMU Container run Jacobi)")
    if a.master == "fmpy":
        coupled = run_fmpy(a.step, stop, overrides, coupling=a.coupling)
    elif a.master == "fmucontainer":
        coupled = run_fmucontainer(write_container(out / "container", a.step, overrides), a.step, stop)
    else:
        ssp = write_ssp(out / "blast_on_panel.ssp", overrides)
        coupled = (run_libcosim if a.master == "libcosim" else run_ecos)(ssp, a.step, stop)
    rigid = run_fmpy(a.step, stop, overrides, rigid=True, coupling=a.coupling)
    write_csv(out / f"coupled_{a.master}.csv", coupled)
    write_csv(out / "rigid_fmpy.csv", rigid)
    png = pathlib.Path(a.png or out / "coupled_blast_sdof.png")
    scheme = "Jacobi" if a.coupling == "jacobi" else "extrapolated Jacobi"
    p = parameters(overrides)
    period = 2.0 * math.pi * math.sqrt(p["panel.mass"] / p["panel.stiffness"])
    title = (f"{p['blast.charge.mass']:g} kg TNT, wall at {p['blast.wall.standoff']:g} m, panel T = {period * 1e3:.3g} ms "
             f"({a.master}, {scheme}, h = {a.step * 1e6:g} us)")
    plot(png, coupled, rigid, title, p["panel.ambient_pressure"])
    gas, panel = energy_balance(coupled, overrides)
    print(f"{a.master}, {scheme}, h = {a.step:g} s, to {stop:g} s; CSV in {out}, plot {png}")
    print(f"{'':22s}{'coupled':>14s}{'rigid':>14s}{'ratio':>8s}")
    sc, sr = summary(coupled), summary(rigid)
    for k, unit in (("max_displacement", "m"), ("ductility", ""), ("wall_impulse", "Pa s"), ("wall_peak_pressure", "Pa")):
        print(f"{k + (' (' + unit + ')' if unit else ''):22s}{sc[k]:14.6g}{sr[k]:14.6g}{sc[k] / sr[k]:8.3f}")
    print(f"energy: gas on the panel {gas:.6e} J, in the panel {panel:.6e} J, mismatch {(gas - panel) / panel:+.2e}")


if __name__ == "__main__":
    main()
