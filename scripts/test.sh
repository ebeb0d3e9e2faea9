#!/usr/bin/env bash
# Every test: the Rust suites (solver, command line, FMI layer in-process and through the
# packaged .fmu), then the packaged FMU in real masters (fmpy, libcosimpy, ecos) with pytest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# The Python environment first: `cargo fmu` builds with cargo-zigbuild from it.
scripts/fmu_env.sh >/dev/null
export PATH="$root/.venv/bin:$PATH"
cargo test
# The criterion benchmarks, once each in test mode (so that they keep compiling and running).
cargo test --benches
# The hand-over timing build (docs/benchmarks/throughput.md) still compiles and passes the team's tests.
cargo test --features team-stats --lib team::
# The step-by-step scaling tool still runs, and its one- and two-thread copies agree bit for bit.
cargo run -q --example paired_scaling -- sod llf 1600
cargo fmu
python -m pytest -q python_tests
