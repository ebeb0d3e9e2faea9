#!/usr/bin/env bash
# The main job: build SphBlast.fmu, then run its `charge` scene through fmpy and report the
# probe pressures (table on stdout, histories as CSV and PNG under out/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# The main job's Python packages only (fmpy, zig, cargo-zigbuild, matplotlib): scripts/test.sh
# adds the tests' (libcosimpy, ecos, dask, pytest, ...).
SPHBLAST_VENV=main scripts/fmu_env.sh >/dev/null
export PATH="$root/.venv/bin:$PATH"
cargo fmu >&2  # its stdout (the .fmu paths) to stderr: stdout is the probe table
python scripts/run_charge.py target/fmu/SphBlast.fmu --out-dir out "$@"
