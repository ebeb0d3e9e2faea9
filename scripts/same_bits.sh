#!/usr/bin/env bash
# Compare the particle files of two builds of `sphblast` byte for byte, on runs that cover
# every solver, both modes, the planar/radial geometries, walls, the active front, re-sorts
# (noh with the exact solver) and the thread team (1 and 2 threads): a change meant to keep
# the arithmetic must print no DIFF. The run summaries (drifts: the conservation ledger;
# counts) are compared too, without their timings.
#
#   scripts/same_bits.sh OLD_BINARY NEW_BINARY [WORK_DIR]
set -euo pipefail
old=$1 new=$2 dir=${3:-$(mktemp -d)}
mkdir -p "$dir"
runs=(
  "--scene sod --solver llf --particles 3200"
  "--scene sod --solver hll --particles 3200 --threads 2"
  "--scene sod --solver exact --particles 3200 --threads 2"
  "--scene woodward_colella --solver llf --particles 1600 --threads 2"
  "--scene woodward_colella --solver hll --particles 1600"
  "--scene woodward_colella --solver exact --particles 1600 --threads 2"
  "--scene woodward_colella --solver exact --particles 1600 --mode paper --threads 2"
  "--scene sedov --solver llf --particles 100 --threads 2"
  "--scene sedov --solver hll --particles 100 --geometry cylindrical --kernel wendland_c2 --threads 2"
  "--scene sedov --solver exact --particles 100 --geometry planar"
  "--scene charge --solver hll --particles 400 --threads 2"
  "--scene noh --solver llf --particles 800 --threads 2"
  "--scene noh --solver exact --particles 800 --threads 1"
  "--scene collision --solver exact --particles 800 --threads 2"
  "--scene vacuum --solver hll --particles 800 --threads 2"
  "--scene free_air --solver hll --threads 2"
  "--scene free_air --solver llf --charge-model balloon --geometry cylindrical --threads 2"
  "--scene blast_left --solver exact --particles 1600 --threads 1"
)
diffs=0
for i in "${!runs[@]}"; do
  # shellcheck disable=SC2086
  "$old" run ${runs[$i]} --out "$dir/old$i.csv" --summary-json "$dir/old$i.json" > /dev/null
  # shellcheck disable=SC2086
  "$new" run ${runs[$i]} --out "$dir/new$i.csv" --summary-json "$dir/new$i.json" > /dev/null
  # The summaries without the timings (the drifts read the conservation ledger, which the
  # particle files do not show).
  strip() { grep -v -E '"(wall|cpu)_seconds"|_per_second|"date"|"machine"|"threads_used"' "$1"; }
  if cmp -s "$dir/old$i.csv" "$dir/new$i.csv" && cmp -s <(strip "$dir/old$i.json") <(strip "$dir/new$i.json"); then echo "same  ${runs[$i]}"; else echo "DIFF  ${runs[$i]}"; diffs=$((diffs + 1)); fi
done
echo "$diffs of ${#runs[@]} runs differ"
[ "$diffs" -eq 0 ]
