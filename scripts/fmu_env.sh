#!/usr/bin/env bash
# Create .venv (python3 -m venv; installs Debian's python3-venv first if python3 lacks
# ensurepip, scripts/system_deps.sh) with the pinned packages of python_tests/requirements.txt
# (the tests'; it includes requirements-main.txt) on first use, or with those of
# python_tests/requirements-main.txt alone (the main job's: fmpy, zig, cargo-zigbuild,
# matplotlib) under SPHBLAST_VENV=main; afterwards only re-install when they changed.
# Usage: scripts/fmu_env.sh            set up, print the venv's python
#        scripts/fmu_env.sh CMD ARGS   set up, then run CMD with .venv/bin first on PATH
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/.venv"
main_req="$root/python_tests/requirements-main.txt"
full_req="$root/python_tests/requirements.txt"
# The full set's stamp covers both files (it includes the main one).
full_want="$(cat "$full_req" "$main_req" | sha256sum | cut -d' ' -f1)"
main_want="$(sha256sum "$main_req" | cut -d' ' -f1)"
full_stamp="$venv/.requirements.sha256"
main_stamp="$venv/.requirements-main.sha256"
case "${SPHBLAST_VENV:-full}" in
    main | full) ;;
    *) echo "fmu_env: SPHBLAST_VENV=${SPHBLAST_VENV} is not main or full" >&2; exit 2 ;;
esac
if [[ "${SPHBLAST_VENV:-full}" == main ]]; then
    req="$main_req" stamp="$main_stamp" want="$main_want"
    # A venv with the full set has the main one too.
    if [[ -f "$full_stamp" && "$(cat "$full_stamp")" == "$full_want" ]]; then
        stamp="$full_stamp" want="$full_want"
    fi
else
    req="$full_req" stamp="$full_stamp" want="$full_want"
fi
# (Re)create it when it is missing or has no pip (a `python3 -m venv` that failed half-way,
# e.g. without Debian's python3-venv, leaves a bin/python behind).
if ! { [[ -x "$venv/bin/python" ]] && "$venv/bin/python" -m pip --version; } >/dev/null 2>&1; then
    "$root/scripts/system_deps.sh" venv
    echo "fmu_env: creating $venv" >&2
    python3 -m venv --clear "$venv" >&2
fi
if [[ ! -f "$stamp" || "$(cat "$stamp")" != "$want" ]]; then
    echo "fmu_env: installing $req" >&2
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$req"
    echo "$want" > "$stamp"
    # Keep the two stamps true together: a full install holds the main set; a main-only
    # install may have changed pins the full set's stamp vouched for.
    if [[ "$stamp" == "$full_stamp" ]]; then echo "$main_want" > "$main_stamp"; else rm -f "$full_stamp"; fi
fi
# The Rust target of the win64 DLLs that `cargo fmu` cross-links with zig (docs/windows.md).
# Idempotent; where it cannot be installed `cargo fmu` writes linux64-only .fmu files with a
# loud warning, or fails under SPHBLAST_REQUIRE_WIN64=1 (scripts/test.sh).
win_target=x86_64-pc-windows-gnu
if ! command -v rustup >/dev/null; then
    echo "fmu_env: no rustup: cannot install the Rust target $win_target (the .fmu files get no win64 binaries)" >&2
elif ! rustup target list --installed 2>/dev/null | grep -qx "$win_target"; then
    echo "fmu_env: rustup target add $win_target" >&2
    rustup target add "$win_target" >&2 ||
        echo "fmu_env: could not install the Rust target $win_target (the .fmu files get no win64 binaries)" >&2
fi
if [[ $# -eq 0 ]]; then
    echo "$venv/bin/python"
else
    export PATH="$venv/bin:$PATH"
    exec "$@"
fi
