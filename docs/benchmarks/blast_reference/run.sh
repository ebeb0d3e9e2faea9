#!/usr/bin/env bash
# Re-runs the independent reference of README.md: build the C code, then every run whose
# summary is in results/ (one core, strictly one after the other; about 50 CPU minutes).
# Arguments of blast1d: mode Nc alpha cq cl cfl rmax tend prefix [fmerge]
#   mode 0 TNT (JWL at rest), 1 ideal-gas balloon of equal energy, 2 Sedov check,
#   3 TNT detonated from the centre (programmed burn).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
out=${1:-results}
mkdir -p "$out"
gcc -O2 -std=c99 -o blast1d blast1d.c -lm
run() { ./blast1d "$@" 2> "${9}.log"; }
run 2 2 0 2 0.1 0.4 1.2 1 "$out/sedov400"
# The convergence family: every spacing halved from level to level.
run 0 25 0.004 2 0.1 0.4 55 0.125 "$out/tnt_L1" 0.5
run 0 50 0.002 2 0.1 0.4 55 0.125 "$out/tnt_L2" 0.5
run 0 100 0.001 2 0.1 0.4 55 0.125 "$out/tnt_L3" 0.5
run 0 200 0.0005 2 0.1 0.4 55 0.125 "$out/tnt_L4" 0.5
run 0 400 0.00025 2 0.1 0.4 55 0.125 "$out/tnt_L5" 0.5
# The far field refined again (the peak converges slowly there).
run 0 200 0.00025 2 0.1 0.4 55 0.125 "$out/tnt_N200_a2.5e-4" 0.5
run 0 200 0.000125 2 0.1 0.4 55 0.125 "$out/tnt_N200_a1.25e-4" 0.5
run 0 400 0.000125 2 0.1 0.4 55 0.125 "$out/tnt_N400_a1.25e-4" 0.5
# Checks: no zone merging; CFL, viscosity coefficients and merge threshold at level 3.
run 0 25 0.004 2 0.1 0.4 55 0.125 "$out/tnt_L1_nomerge"
run 0 100 0.001 2 0.1 0.2 55 0.125 "$out/sens_L3_cfl02" 0.5
run 0 100 0.001 2 0 0.4 55 0.125 "$out/sens_L3_cl0" 0.5
run 0 100 0.001 2 0.3 0.4 55 0.125 "$out/sens_L3_cl03" 0.5
run 0 100 0.001 1.5 0.1 0.4 55 0.125 "$out/sens_L3_cq15" 0.5
run 0 100 0.001 2 0.1 0.4 55 0.125 "$out/sens_L3_fm025" 0.25
# The ideal-gas balloon of equal energy.
run 1 100 0.001 2 0.1 0.4 55 0.125 "$out/balloon_L3" 0.5
run 1 200 0.0005 2 0.1 0.4 55 0.125 "$out/balloon_L4" 0.5
# The charge detonated from its centre (programmed burn, D = 6930 m/s) instead of at rest.
run 3 100 0.001 2 0.1 0.4 55 0.125 "$out/det_L3" 0.5
run 3 200 0.0005 2 0.1 0.4 55 0.125 "$out/det_L4" 0.5
run 3 400 0.00025 2 0.1 0.4 55 0.125 "$out/det_L5" 0.5
run 3 800 0.00025 2 0.1 0.4 55 0.125 "$out/det_N800_a2.5e-4" 0.5
run 3 400 0.000125 2 0.1 0.4 55 0.125 "$out/det_L6" 0.5
# The near field (NEAR=1: probes at 0.2, 0.3, 0.4, 0.5, 0.7, 1, 1.5 m), detonated and at rest,
# to 3 m and 3 ms.
for m in 3 0; do
    n=$([ "$m" = 3 ] && echo det || echo rest)
    NEAR=1 run "$m" 100 0.001 2 0.1 0.4 3 0.003 "$out/near_${n}_L3" 0.5
    NEAR=1 run "$m" 200 0.0005 2 0.1 0.4 3 0.003 "$out/near_${n}_L4" 0.5
    NEAR=1 run "$m" 400 0.00025 2 0.1 0.4 3 0.003 "$out/near_${n}_L5" 0.5
done
# Equilibrium air (mode 4; mode 5 detonated) instead of the gamma = 1.4 gas; to 12 m and
# 16 ms the probes to Z = 5 read the same as in the full domain (checked at L3: identical).
run 4 50 0.002 2 0.1 0.4 55 0.125 "$out/air_L2" 0.5
run 4 100 0.001 2 0.1 0.4 12 0.016 "$out/air_L3_z5" 0.5
run 5 50 0.002 2 0.1 0.4 12 0.016 "$out/detair_L2_z5" 0.5
run 3 50 0.002 2 0.1 0.4 12 0.016 "$out/det_L2_z5" 0.5
# A stand-in for afterburning: AB_Q J/m3 of charge released at a constant rate over
# [AB_T1, AB_T2] s (level 2, ideal air).
for w in "7e8 5e-5 5e-4" "1.75e9 5e-5 5e-4" "2.1e9 5e-5 5e-4" "3.5e9 5e-5 5e-4" "1.75e9 1e-5 1e-4" \
    "1.75e9 1e-4 1e-3" "1.75e9 5e-4 5e-3" "3.5e9 2e-4 2e-3" "7e9 2e-4 2e-3"; do
    set -- $w
    AB_Q=$1 AB_T1=$2 AB_T2=$3 ./blast1d 0 50 0.002 2 0.1 0.4 55 0.125 "$out/ab_$1_$2_$3" 0.5 2> "$out/ab_$1_$2_$3.log"
done
