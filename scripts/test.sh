#!/usr/bin/env bash
# Every test: the Rust suites (solver, command line, FMI layer in-process and through the
# packaged .fmu), then the packaged FMU in real masters (fmpy, libcosimpy, ecos) with pytest.
# On a fresh machine it installs what it needs first: the Debian packages (scripts/system_deps.sh),
# the Python venv with the pinned packages, zig and cargo-zigbuild among them (scripts/fmu_env.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# System packages first, when missing (apt-get; one clear line where it cannot install them):
# libclang-dev for bindgen in fmi-sys (a dev-dependency), libtbb12 for ecospy, and
# python3-venv when there is no working .venv yet and python3 lacks ensurepip.
scripts/system_deps.sh libclang libtbb venv
# libtbb12 is there now, so ecos' test must run, not skip (python_tests/test_ecos.py).
export SPHBLAST_REQUIRE_ECOS=1
# The Python environment: `cargo fmu` builds with cargo-zigbuild from it (fmu_env.sh also adds
# the Rust target x86_64-pc-windows-gnu). Every .fmu must carry its win64 DLL here.
SPHBLAST_VENV=full scripts/fmu_env.sh >/dev/null
export SPHBLAST_REQUIRE_WIN64=1
export PATH="$root/.venv/bin:$PATH"
# The sphblast Python package (python/) into the venv, re-installed on every run so that the
# tests (python_tests/test_package.py) see the current source; its pins are already there.
python -m pip install --quiet --disable-pip-version-check --no-deps ./python
cargo test
# The criterion benchmarks, once each in test mode (so that they keep compiling and running).
cargo test --benches
# The hand-over timing build (docs/benchmarks/throughput.md) still compiles and passes the team's tests.
cargo test --features team-stats --lib team::
# The step-by-step scaling tool still runs, and its one- and two-thread copies agree bit for bit.
cargo run -q --example paired_scaling -- sod llf 1600
cargo test --manifest-path sdof/Cargo.toml
cargo fmu
# The release command line, which the P-I package tests run (python_tests/test_pi.py).
cargo build --release --bin sphblast
# The win64 DLLs of the .fmu: PE32+ x86-64, the fmi2 exports of the .so, system imports only;
# one step under wine where wine is installed (fmu/tests/win64.rs).
cargo test --manifest-path fmu/Cargo.toml --target-dir target/fmu-tool
python -m pytest -q python_tests
