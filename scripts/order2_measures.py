#!/usr/bin/env python3
"""Figures of docs/benchmarks/second_order.md measured on particle CSVs (`sphblast run --out`):
woodward_colella's two contacts (particles on the 10-90 % eps ramp, eps overshoot against the
refined reference), noh's wall particle and plateau, and the vacuum noise in the undisturbed gas.

Usage: scripts/order2_measures.py [path/to/sphblast]   (default target/release/sphblast)
"""
import csv
import subprocess
import sys
import tempfile

BIN = sys.argv[1] if len(sys.argv) > 1 else "target/release/sphblast"


def run(*args):
    with tempfile.NamedTemporaryFile(suffix=".csv") as f:
        subprocess.run([BIN, "run", *args, "--out", f.name], check=True, stdout=subprocess.DEVNULL)
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(f.name))]


def contact(rows, lo, hi, e1, e2):
    a, b = min(e1, e2), max(e1, e2)
    t1, t2 = a + 0.1 * (b - a), a + 0.9 * (b - a)
    sel = [r for r in rows if lo <= r["x"] <= hi]
    n = sum(1 for r in sel if t1 < r["eps"] < t2)
    return n, max(r["eps"] for r in sel) / max(r["eps_ref"] for r in sel) - 1


for solver, order in [("hll", "1"), ("hll", "2"), ("exact", "2"), ("hllc", "2")]:
    rows = run("--scene", "woodward_colella", "--solver", solver, "--order", order, "--particles", "800")
    c1, c2 = contact(rows, 0.40, 0.64, 1272, 124), contact(rows, 0.775, 0.84, 47.4, 290)
    print(f"woodward_colella N=800 {solver} order {order}: contact 0.60 {c1[0]} particles {c1[1]:+.3f}, "
          f"contact 0.80 {c2[0]} particles {c2[1]:+.3f}")
for solver in ["llf", "hll", "exact", "hllc"]:
    for n in [200, 400, 800]:
        rows = run("--scene", "noh", "--solver", solver, "--order", "2", "--particles", str(n))
        pl = [r for r in rows if 0.05 <= r["x"] <= 0.15]
        plateau = sum(r["m"] for r in pl) / sum(r["m"] / r["rho"] for r in pl)
        up = [r["rho"] for r in rows if r["x"] > 0.3]
        print(f"noh N={n} {solver} order 2: wall rho {rows[0]['rho']:.3f} eps {rows[0]['eps']:.3f}, "
              f"plateau {plateau:.3f}, upstream rho {min(up):.3f}-{max(up):.3f}")
for solver in ["llf", "hll", "exact", "hllc"]:
    for order in ["1", "2"]:
        rows = run("--scene", "vacuum", "--solver", solver, "--order", order)
        und = [(abs(r["rho"] - 1), r["x"]) for r in rows if r["rho_ref"] == 1.0]
        hl = max(x for _, x in und if x < 0.5)
        hr = min(x for _, x in und if x > 0.5)
        far = [d for d, x in und if x < hl - 0.05 or x > hr + 0.05]
        print(f"vacuum N=400 {solver} order {order}: max |rho - 1| {max(far):.2e} (undisturbed, > 0.05 from the heads)")
