#!/usr/bin/env bash
# Runs every test of the project. Installs what a fresh machine lacks first:
# GMP/MPFR for the `inari` interval oracle (crates/intervade-oracle), binutils for objdump.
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

need_apt=()
for pkg in libgmp-dev libmpfr-dev m4 pkg-config; do
    dpkg -s "$pkg" >/dev/null 2>&1 || need_apt+=("$pkg")
done
command -v objdump >/dev/null 2>&1 || need_apt+=(binutils)
if [ ${#need_apt[@]} -gt 0 ]; then
    apt_install "${need_apt[@]}"
fi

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

# Release mode: the soundness property tests check 10^5 samples and are slow unoptimised.
cargo test --workspace --release
# The CLI binary that test built (its integration tests run it).
if [ "$(uname -m)" = x86_64 ]; then
    [ -f target/release/intervade ] || cargo build --release -p intervade-cli --bin intervade
    no_avx "the release CLI" target/release/intervade
fi

# The inari oracle (its own package, outside the workspace: inari needs AVX + FMA, and only
# this build gets them; its own target dir, so the workspace's build stays valid): the
# interval arithmetic (f64, f32), near_touch.rs and the core's unit tests in f64, then the
# last two again in f32. x86-64 only (inari supports no other architecture we build on).
if [ "$(uname -m)" = x86_64 ]; then
    oracle=(--release --manifest-path crates/intervade-oracle/Cargo.toml --target-dir target/oracle)
    RUSTFLAGS="-C target-cpu=haswell" cargo test "${oracle[@]}"
    RUSTFLAGS="-C target-cpu=haswell" cargo test "${oracle[@]}" --features f32 --test near_touch --test core_unit_tests
else
    echo "skipped: the inari oracle tests (crates/intervade-oracle) need x86-64" >&2
fi

# The C ABI: header current, C and C++ examples built with -Werror and run, the
# allocation-free Cortex-M4F probe.
bash scripts/test-c.sh
if [ "$(uname -m)" = x86_64 ]; then
    no_avx "the C library" target/release/libintervade_c.so
fi
# The Python package: built into a venv with pip (maturin), then its pytest suite (and the
# same check of the built extension).
bash scripts/test-python.sh
