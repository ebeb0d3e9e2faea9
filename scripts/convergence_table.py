#!/usr/bin/env python3
"""Convergence table from `sphblast table` runs at N = 100, 200, 400, 800.

Usage: scripts/convergence_table.py SPHBLAST_BINARY > docs/convergence.md
Runs the binary's `table` command at each N (into a temporary folder), then prints, per
scene x solver x mode, L1(rho) at each N, the observed order log2(e_200/e_800)/2 and the
epsilon spike at the contact at each N.
"""
import math
import subprocess
import sys
import tempfile

NS = [100, 200, 400, 800]


def main():
    binary = sys.argv[1]
    rows = {}
    header = ""
    with tempfile.TemporaryDirectory() as tmp:
        for n in NS:
            out = f"{tmp}/l1_{n}.md"
            subprocess.run([binary, "table", "--particles", str(n), "--out", out], check=True, stdout=subprocess.DEVNULL)
            for line in open(out):
                if line.startswith("Produced by"):
                    header = line.split(" on ", 1)[1].strip()
                c = [x.strip() for x in line.split("|")[1:-1]]
                if len(c) == 11 and c[0] not in ("scene",) and not c[0].startswith("-"):
                    rows.setdefault((c[0], c[1], c[2]), {})[n] = (float(c[4]), c[8])
    print("# Convergence of L1(ρ) with resolution\n")
    print(f"Produced by `scripts/convergence_table.py target/release/sphblast > docs/convergence.md` (runs of {header}).")
    print("Order = log2(L1(200)/L1(800))/2. ε spike: ε overshoot at the contact (≤ 0: no spike).\n")
    print("| scene | solver | mode | L1 ρ N=100 | 200 | 400 | 800 | order | ε spike at 100 / 200 / 400 / 800 |")
    print("|---|---|---|---:|---:|---:|---:|---:|---|")
    for key in sorted(rows):
        v = [rows[key][n][0] for n in NS]
        order = math.log2(v[1] / v[3]) / 2
        spikes = " / ".join(rows[key][n][1] for n in NS)
        print(f"| {' | '.join(key)} | " + " | ".join(f"{x:.3e}" for x in v) + f" | {order:.2f} | {spikes} |")


if __name__ == "__main__":
    main()
