#!/usr/bin/env python3
"""Density of the `shu_osher` scene at t = 1.8 against the stored reference.

    scripts/shu_osher_plot.py [--particles 200,400] [--solver hllc] [--out docs/benchmarks/profile_shu_osher.png]

Runs target/release/sphblast (or $SPHBLAST_CLI) once per resolution with `--out`, draws the
particles' density over the reference table (data/reference/shu_osher.csv, 64000 cells
averaged onto 16000), the whole domain and a zoom on the short waves behind the shock.
"""
import argparse
import csv
import os
import pathlib
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent


def table():
    rows = [r for r in open(ROOT / "data" / "reference" / "shu_osher.csv") if not r.startswith("#")]
    rd = csv.DictReader(rows)
    xs, rho = [], []
    for r in rd:
        xs.append(float(r["x"]))
        rho.append(float(r["rho"]))
    return xs, rho


def run(cli, n, solver, out):
    subprocess.run([cli, "run", "--scene", "shu_osher", "--particles", str(n), "--solver", solver, "--threads", "1",
                    "--out", out, "--no-progress"], check=True, stdout=subprocess.DEVNULL)
    xs, rho = [], []
    with open(out) as f:
        for r in csv.DictReader(f):
            xs.append(float(r["x"]))
            rho.append(float(r["rho"]))
    return xs, rho


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--particles", default="200,400")
    ap.add_argument("--solver", default="hllc")
    ap.add_argument("--out", default=str(ROOT / "docs" / "benchmarks" / "profile_shu_osher.png"))
    a = ap.parse_args()
    cli = os.environ.get("SPHBLAST_CLI", str(ROOT / "target" / "release" / "sphblast"))
    xr, rr = table()
    fig, axes = plt.subplots(2, 1, figsize=(9, 7))
    with tempfile.TemporaryDirectory() as d:
        runs = [(n, run(cli, int(n), a.solver, os.path.join(d, f"so{n}.csv"))) for n in a.particles.split(",")]
    for ax, (lo, hi) in zip(axes, [(-5, 5), (0.4, 2.5)]):
        ax.plot(xr, rr, "k-", lw=0.8, label="reference (64000 cells)")
        for (n, (xs, rho)), mk in zip(runs, ["o", "."]):
            ax.plot(xs, rho, mk, ms=2.5, label=f"SPH {a.solver}, order 2, N = {n}")
        ax.set_xlim(lo, hi)
        ax.set_xlabel("x")
        ax.set_ylabel("density")
        ax.grid(alpha=0.3)
    axes[1].set_ylim(2.8, 4.9)
    axes[0].legend(loc="lower left", fontsize=8)
    axes[0].set_title("Shu-Osher, t = 1.8")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
