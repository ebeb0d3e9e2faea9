#!/usr/bin/env bash
# Install the Debian packages that the README's commands need, when they are missing:
# `apt-get update` once, then `apt-get install --no-install-recommends`, as root or through
# sudo. Where that is not possible it prints one line naming the packages and exits 1 (so a
# missing library never shows up later as a build-script backtrace or a skipped test).
# Usage: scripts/system_deps.sh NEED...
#   libclang  libclang-dev   bindgen, in the build script of fmi-sys (dev-dependency of the
#                            tests: fmi's importer and the signature check in src/fmi/tests.rs),
#                            parses the official FMI headers with it. Also satisfied by any
#                            installed libclang-N-dev or by LIBCLANG_PATH.
#   libtbb    libtbb12       ecospy's engine links it (python_tests/test_ecos.py)
#   venv      python3-venv   `python3 -m venv` needs ensurepip (Debian ships it separately);
#                            satisfied without it when .venv already works
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
me="system_deps"

ldconfig_p() { PATH="$PATH:/sbin:/usr/sbin" ldconfig -p 2>/dev/null || true; }

have() {
    case "$1" in
        libclang)
            [[ -n "${LIBCLANG_PATH:-}" ]] && return 0
            if command -v dpkg-query >/dev/null; then
                # libclang-14-dev etc.; not libclang-cpp*, which has no libclang.so.
                dpkg-query -W -f='${db:Status-Status}\n' 'libclang-[0-9]*-dev' 2>/dev/null | grep -qx installed
            else
                ldconfig_p | grep -qE '/libclang(-[0-9.]+)?\.so'
            fi ;;
        libtbb)
            ldconfig_p | grep -q 'libtbb\.so\.12' ;;
        venv)
            { [[ -x "$root/.venv/bin/python" ]] && "$root/.venv/bin/python" -m pip --version; } >/dev/null 2>&1 ||
                python3 -c 'import venv, ensurepip' >/dev/null 2>&1 ;;
        *)
            echo "$me: unknown need '$1' (libclang, libtbb, venv)" >&2; exit 2 ;;
    esac
}

package() {
    case "$1" in
        libclang) echo libclang-dev ;;
        libtbb) echo libtbb12 ;;
        venv) echo python3-venv ;;
    esac
}

missing=()
for need in "$@"; do
    have "$need" || missing+=("$(package "$need")")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

sudo=()
if [[ $EUID -ne 0 ]]; then
    if command -v sudo >/dev/null && { sudo -n true 2>/dev/null || [[ -t 0 ]]; }; then
        sudo=(sudo)
    else
        echo "$me: missing Debian package(s) ${missing[*]}: run 'apt-get install ${missing[*]}' as root, then rerun" >&2
        exit 1
    fi
fi
if ! command -v apt-get >/dev/null; then
    echo "$me: missing ${missing[*]} (Debian package names) and no apt-get here: install the equivalent, then rerun" >&2
    exit 1
fi
echo "$me: installing ${missing[*]} (apt-get)" >&2
log="$(mktemp)"
if ! { "${sudo[@]}" apt-get update -qq &&
       "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
     } >"$log" 2>&1; then
    tail -n 15 "$log" >&2
    rm -f "$log"
    echo "$me: apt-get could not install ${missing[*]}: install them, then rerun" >&2
    exit 1
fi
rm -f "$log"
# Installed; check again (e.g. python3 that is not Debian's gains no ensurepip from python3-venv).
for need in "$@"; do
    if ! have "$need"; then
        if [[ "$need" == venv ]]; then
            echo "$me: $(command -v python3) has no venv/ensurepip module even with python3-venv installed: use a python3 that has it, then rerun" >&2
        else
            echo "$me: $(package "$need") installed but still not found: check the installation, then rerun" >&2
        fi
        exit 1
    fi
done
