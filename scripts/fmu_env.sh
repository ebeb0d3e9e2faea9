#!/usr/bin/env bash
# Create .venv (python3 -m venv; installs Debian's python3-venv first if python3 lacks
# ensurepip, scripts/system_deps.sh) with the pinned packages of python_tests/requirements.txt
# on first use; afterwards only re-install when the requirements changed.
# Usage: scripts/fmu_env.sh            set up, print the venv's python
#        scripts/fmu_env.sh CMD ARGS   set up, then run CMD with .venv/bin first on PATH
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/.venv"
req="$root/python_tests/requirements.txt"
stamp="$venv/.requirements.sha256"
want="$(sha256sum "$req" | cut -d' ' -f1)"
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
fi
if [[ $# -eq 0 ]]; then
    echo "$venv/bin/python"
else
    export PATH="$venv/bin:$PATH"
    exec "$@"
fi
