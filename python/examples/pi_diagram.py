"""P-I diagram of a 1 m2 cladding panel (Sdof.fmu) under the reflected blast of TNT on a rigid
wall (SphBlast command line), iso-damage curves mu = 1, 2, 5 for Z = 2 ... 20 m/kg^(1/3).

    python python/examples/pi_diagram.py [--particles 20] [--out-dir out]

Writes OUT_DIR/pi_diagram.png and OUT_DIR/pi_diagram.csv (OUT_DIR: default out/ in the current
directory, created if missing). The committed docs/pi_diagram.* are regenerated from the
repository root with `python python/examples/pi_diagram.py --out-dir docs`. Needs
target/release/sphblast (`cargo build --release`, or $SPHBLAST_CLI) and target/fmu/Sdof.fmu
(`cargo fmu`, or $SDOF_FMU). One SphBlast run of 1 kg per Z (Hopkinson-Cranz scaling gives every other charge
at that Z), then the bisections on the charge mass on a local dask cluster.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import sphblast

# Light cladding panel, 1 m2: effective mass 50 kg, natural period 5 ms, yields at 10 kN
# (10 kPa uniform), x_e = R_u / K = 0.13 mm; undamped (the asymptotes are undamped).
PANEL = {"mass": 50.0, "stiffness": 50.0 * (2 * 3.141592653589793 / 5e-3) ** 2, "yield_resistance": 1.0e4,
         "area": 1.0}
Z = [2.0, 3.0, 4.0, 5.0, 7.0, 10.0, 14.0, 20.0]
MU = [1.0, 2.0, 5.0]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--particles", type=int, default=20, help="SphBlast particles per charge radius (default 20, the committed docs/pi_diagram.*)")
    ap.add_argument("--out-dir", default="out",
                    help="where pi_diagram.png/.csv go (default out, created if missing; "
                         "--out-dir docs regenerates the committed docs/pi_diagram.*)")
    a = ap.parse_args()
    out = Path(a.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    loads = []
    for z in Z:
        s = time.perf_counter()
        ld = sphblast.wall_load(z, particles=a.particles)
        loads.append(ld)
        print(f"Z = {z:5.1f}: 1 kg wall load, peak {ld.peak:10.4g} Pa, impulse {ld.impulse:8.4g} Pa s (as computed), "
              f"{len(ld.t)} samples ({time.perf_counter() - s:.1f} s)")
    t1 = time.perf_counter()
    df = sphblast.pi_diagram(Z, MU, PANEL, loads=loads, plot=out / "pi_diagram.png")
    t2 = time.perf_counter()
    df.to_csv(out / "pi_diagram.csv", index=False)
    T = sphblast.pi.natural_period(PANEL)
    print(f"panel: T = {T * 1e3:.3g} ms, x_e = {PANEL['yield_resistance'] / PANEL['stiffness'] * 1e3:.3g} mm")
    for m in MU:
        print(f"mu = {m:g}: impulsive asymptote {sphblast.impulsive_asymptote(m, PANEL):.4g} Pa s, "
              f"quasi-static {sphblast.quasi_static_asymptote(m, PANEL):.4g} Pa")
    print(df[["z", "mu", "charge_mass", "standoff", "impulse", "peak_pressure", "ductility", "evaluations",
              "bracketed"]].to_string(index=False))
    print(f"blast runs {t1 - t0:.1f} s, SDOF bisections {t2 - t1:.1f} s; wrote {out / 'pi_diagram.png'}, "
          f"{out / 'pi_diagram.csv'}")


if __name__ == "__main__":
    main()
