"""Tables of README.md from results/*_summary.txt: the peak overpressure per level and the
converged estimate of peak, arrival, positive duration and impulse.

    python3 converged.py [results_dir [det]]

Converged estimate over the three finest far-field spacings (α = 5e-4, 2.5e-4, 1.25e-4: L4,
L5, L6): with f1, f2, f3 the values and r = (f3 − f2)/(f2 − f1), Richardson
f∞ = f3 + (f3 − f2) r/(1 − r) where 0 < r < 0.85 (monotone, converging), the error bar
max(|f∞ − f3|, |f3 − f2|); otherwise the finest value f3 with the spread max(|f3 − f2|, |f3 − f1|).
"""
import os
import sys

here = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")
# `converged.py results det`: the charge detonated by the programmed burn (mode 3), whose
# levels L3 ... L6 exist; the estimate uses L4, L5, L6 in both families.
if len(sys.argv) > 2 and sys.argv[2] == "det":
    LEVELS = ["det_L3", "det_L3", "det_L3", "det_L4", "det_L5", "det_L6"]  # L1, L2 stand in as L3
else:
    LEVELS = ["tnt_L1", "tnt_L2", "tnt_L3", "tnt_L4", "tnt_L5", "tnt_N400_a1.25e-4"]  # L1 ... L6
Z = [1, 1.5, 2, 3, 5, 7, 10, 15, 20, 30, 40]


def load(name):
    """{R: (P_so kPa, t_a ms, t_o ms, i_s kPa·ms)} and the CPU seconds of one run."""
    with open(os.path.join(here, name + "_summary.txt")) as f:
        lines = f.readlines()
    cpu = float(lines[0].split("cpu_s")[1])
    rows = {float(l.split()[0]): tuple(float(x) for x in l.split()[1:5]) for l in lines if not l.startswith("#")}
    return rows, cpu


runs = [load(n) for n in LEVELS]
print("| Z | " + " | ".join(f"L{k + 1}" for k in range(len(runs))) + " |")
for z in Z:
    print(f"| {z:g} | " + " | ".join(f"{r[float(z)][0]:.4g}" for r, _ in runs) + " |")
print("CPU s: " + " / ".join(f"{c:.1f}" for _, c in runs))


def estimate(f1, f2, f3):
    d1, d2 = f2 - f1, f3 - f2
    if d1 != 0 and 0 < d2 / d1 < 0.85:
        r = d2 / d1
        f = f3 + d2 * r / (1 - r)
        return f, max(abs(f - f3), abs(d2))
    return f3, max(abs(d2), abs(f3 - f1))


print("\n| Z | P_so kPa | t_a ms | t_o ms | i_s kPa·ms |")
for z in Z:
    cells = []
    for k in range(4):
        f, e = estimate(*(r[float(z)][k] for r, _ in runs[3:]))
        cells.append(f"{f:.4g} ± {e:.2g}")
    print(f"| {z:g} | " + " | ".join(cells) + " |")
