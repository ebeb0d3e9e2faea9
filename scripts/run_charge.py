#!/usr/bin/env python3
"""Run the `charge` scene of SphBlast.fmu through fmpy and report the blast at the probes.

    .venv/bin/python scripts/run_charge.py [target/fmu/SphBlast.fmu] [--out-dir out]
                                           [--energy 1e8] [--particles 400] [--stop 3.5e-4]

Builds nothing: make the .fmu first with `cargo fmu`. Prints a table of peak pressure,
impulse and arrival time per probe (and the planar Sedov prediction for the arrival),
writes the probe pressure histories to <out-dir>/probe_pressure.csv and a plot to
<out-dir>/probe_pressure.png, and says where the .fmu is.
"""

import argparse
import csv
import pathlib
import sys
import time

import numpy as np
from fmpy import read_model_description, simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parent.parent
XI0 = 1.2290  # planar Sedov constant for gamma = 1.4, energy counted in x >= 0 next to a wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default_fmu = str(ROOT / "target" / "fmu" / "SphBlast.fmu")
    ap.add_argument("fmu_path", nargs="?", default=None, help=f"the .fmu (default {default_fmu})")
    ap.add_argument("--fmu", default=None, help="the .fmu (same as the positional argument)")
    ap.add_argument("--out-dir", "--out", dest="out", default=str(ROOT / "out"), help="where the CSV and PNG go (default out/)")
    ap.add_argument("--energy", type=float, default=None, help="charge_energy in J/m2 (default: the FMU's start value, 1e8)")
    ap.add_argument("--particles", type=int, default=None, help="particles per metre (default 400)")
    ap.add_argument("--stop", type=float, default=None, help="stop time in s (default: the FMU's default experiment)")
    ap.add_argument("--interval", type=float, default=None, help="communication step in s (default: the default experiment's)")
    a = ap.parse_args()

    fmu = pathlib.Path(a.fmu_path or a.fmu or default_fmu)
    if not fmu.is_file():
        sys.exit(f"{fmu} not found: build it with `cargo fmu` first")
    md = read_model_description(str(fmu))
    by = {v.name: v for v in md.modelVariables}
    scene = {it.name: int(it.value) for it in by["scene"].declaredType.items}["charge"]
    start = {"scene": scene}
    if a.energy is not None:
        start["charge_energy"] = a.energy
    if a.particles is not None:
        start["particles"] = a.particles
    stop = a.stop if a.stop is not None else float(md.defaultExperiment.stopTime)
    interval = a.interval if a.interval is not None else float(md.defaultExperiment.stepSize)
    kinds = ("pressure", "peak_pressure", "impulse", "arrival_time")
    outputs = [f"probe[{k}].{f}" for k in range(1, 9) for f in kinds] + ["total_energy", "step_count", "wall_pressure", "particle_count"]

    t0 = time.perf_counter()
    r = simulate_fmu(str(fmu), start_values=start, stop_time=stop, output_interval=interval, output=outputs)
    wall = time.perf_counter() - t0

    def val(name, key=None):
        return float(start.get(name, by[name].start)) if key is None else key

    energy = val("charge_energy")
    rho0 = val("ambient.density")
    width, length = val("charge.width"), val("tube.length")
    xs = []
    for k in range(1, 9):
        x = val(f"probe[{k}].position")
        xs.append(x if x != -1.0 else width + (k - 0.5) * (length - width) / 8)

    count = int(r["particle_count"][-1])
    print(f"charge scene: E = {energy:.4g} J/m2, rho0 = {rho0} kg/m3, charge width {width} m, tube {length} m, "
          f"{count} particles ({count / length:.0f} per metre)")
    print(f"simulated 0 .. {stop:.4g} s in {len(r) - 1} communication steps ({int(r['step_count'][-1])} solver substeps, {wall:.2f} s wall)")
    print()
    print(f"{'probe':>5} {'x [m]':>8} {'peak p [Pa]':>12} {'impulse [Pa s]':>15} {'arrival [ms]':>13} {'Sedov [ms]':>11}")
    for k, x in enumerate(xs, 1):
        peak = r[f"probe[{k}].peak_pressure"][-1]
        imp = r[f"probe[{k}].impulse"][-1]
        arr = r[f"probe[{k}].arrival_time"][-1]
        sedov = (x / XI0) ** 1.5 * (rho0 / energy) ** 0.5  # R(t) = xi0 (E t^2/rho0)^(1/3) solved for t
        arr_s = f"{arr * 1e3:13.4f}" if arr >= 0 else f"{'-':>13}"
        print(f"{k:>5} {x:8.4f} {peak:12.4e} {imp:15.4e} {arr_s} {sedov * 1e3:11.4f}")
    print(f"\ntotal energy {r['total_energy'][-1]:.6e} J/m2; peak wall pressure {r['wall_pressure'].max():.4e} Pa"
          " (the largest at a communication point)")
    print(f"(peak p, impulse and arrival are the FMU's own figures over every solver substep; the CSV and the plot"
          f" sample p at the {interval:.3g} s communication points and can miss a peak between them)")

    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    csv_path = out / "probe_pressure.csv"
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s"] + [f"probe{k}_pressure_Pa_at_{x:.4f}m" for k, x in enumerate(xs, 1)])
        for i in range(len(r)):
            w.writerow([repr(float(r["time"][i]))] + [repr(float(r[f"probe[{k}].pressure"][i])) for k in range(1, 9)])

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5), dpi=120)
    for k, x in enumerate(xs, 1):
        ax.plot(r["time"] * 1e3, r[f"probe[{k}].pressure"] / 1e6, label=f"probe {k} (x = {x:.2f} m)")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("pressure [MPa]")
    ax.set_yscale("log")
    ax.set_title(f"SphBlast.fmu, charge scene: E = {energy:.3g} J/m$^2$")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    png_path = out / "probe_pressure.png"
    fig.savefig(png_path)

    print(f"\nwrote {csv_path}")
    print(f"wrote {png_path}")
    print(f"FMU: {fmu.resolve()}")


if __name__ == "__main__":
    main()
