#!/usr/bin/env bash
# The Python package's tests on a fresh machine: a virtualenv, the build and test tools,
# `pip install ./python` (maturin builds crates/intervade-py in release mode), then pytest
# on python/tests (which also runs every example in examples/python/).
#
#   bash scripts/test-python.sh            # venv in .venv (reused if present)
#   INTERVADE_VENV=/tmp/venv bash scripts/test-python.sh
set -euo pipefail
cd "$(dirname "$0")/.."

# apt_install PKG...: Debian packages, as root directly, otherwise through sudo; without
# either, says which packages to install and fails.
apt_install() {
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1; then
            sudo=(sudo)
        else
            echo "error: missing system packages: $*" >&2
            echo "       install them as root (Debian): apt-get install -y $*" >&2
            exit 1
        fi
    fi
    if ! command -v apt-get >/dev/null 2>&1; then
        echo "error: missing system packages: $* (Debian names); no apt-get here: install them with the system's package manager" >&2
        exit 1
    fi
    echo "installing $*" >&2
    "${sudo[@]}" apt-get update -qq
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null
}

# no_avx NAME FILE: FILE, a binary the project ships, runs on baseline x86-64: it has no AVX
# (ymm) or FMA (vfmadd) instruction except in the variants that dependencies pick at run time
# by CPUID (functions named *avx* or *fma_with_fma*: memchr, rand_chacha, crc32fast,
# simd-adler32, ab_glyph_rasterizer, libm's and compiler_builtins' fma). A build with
# `-C target-cpu=haswell` has them everywhere (the CLI then had ~19 000, against ~400 in
# those variants). Only the oracle package is built with AVX + FMA.
no_avx() {
    local name="$1" file="$2" dis
    if [ ! -f "$file" ]; then
        echo "error: $name: $file was not built" >&2
        exit 1
    fi
    dis=$(mktemp)
    if ! objdump -d --no-show-raw-insn "$file" >"$dis"; then
        rm -f "$dis"
        echo "error: objdump -d $file failed" >&2
        exit 1
    fi
    if ! awk -v name="$name" -v file="$file" '
        /^[0-9a-f]+ <.*>:$/ { fn = substr($2, 2, length($2) - 3); next }
        /ymm|vfmadd/ {
            if (fn ~ /avx|fma_with_fma/) { dispatched++; next }
            other++
            if (!(fn in bad)) { bad[fn] = 1; nbad++; if (nbad <= 10) list = list "\n    " fn }
        }
        END {
            if (other) {
                printf "error: %s (%s) has %d AVX/FMA instructions (ymm|vfmadd) in %d functions that are not runtime-dispatched variants (it would crash on a CPU without AVX2; is -C target-cpu set in RUSTFLAGS or a .cargo/config.toml?):%s\n", name, file, other, nbad, list > "/dev/stderr"
                exit 1
            }
            printf "ok - %s is baseline x86-64: no ymm/vfmadd in %s outside runtime-dispatched variants (%d there)\n", name, file, dispatched
        }' "$dis"; then
        rm -f "$dis"
        exit 1
    fi
    rm -f "$dis"
}

# objdump, for the check of the built extension below.
if [ "$(uname -m)" = x86_64 ] && ! command -v objdump >/dev/null 2>&1; then
    apt_install binutils
fi

venv="${INTERVADE_VENV:-.venv}"
python="${PYTHON:-python3}"
if [ ! -x "$venv/bin/python" ]; then
    if ! "$python" -m venv "$venv"; then
        # Debian's python3 needs python3-venv for `-m venv`.
        apt_install python3-venv
        "$python" -m venv "$venv"
    fi
fi
py="$venv/bin/python"
# maturin's build hook runs `maturin` from PATH: the venv's.
export PATH="$(cd "$venv" && pwd)/bin:$PATH"
"$py" -m pip install -q --upgrade pip
"$py" -m pip install -q "maturin==1.16.0" numpy pytest hypothesis matplotlib
# The package itself, built from source with the maturin just installed, for baseline
# x86-64: no `-C target-cpu` / `-C target-feature` from the environment (the oracle tests'
# `-C target-cpu=haswell` in scripts/test.sh is given to their command alone).
for var in RUSTFLAGS CARGO_ENCODED_RUSTFLAGS CARGO_BUILD_RUSTFLAGS CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUSTFLAGS; do
    if [[ "${!var:-}" == *target-cpu* || "${!var:-}" == *target-feature* ]]; then
        echo "note: unsetting $var (${!var}) for the wheel: it must run on baseline x86-64" >&2
        unset "$var"
    fi
done
"$py" -m pip install -q --no-build-isolation --force-reinstall --no-deps ./python
"$py" -c 'import intervade, sys; print(f"intervade {intervade.__version__} from {intervade.__file__}", file=sys.stderr)'
# The built extension runs on any x86-64 CPU (see no_avx above).
if [ "$(uname -m)" = x86_64 ]; then
    no_avx "the Python extension" "$("$py" -c 'import intervade._native as m; print(m.__file__)')"
fi
# From the repository root, so that `import intervade` is the installed package, not the
# source folder python/intervade (which has no native module).
MPLBACKEND=Agg "$py" -m pytest python/tests -q "$@"
