#!/usr/bin/env bash
# Runs every test of the project. Installs what a fresh machine lacks first:
# GMP/MPFR for the `inari` interval oracle (crates/intervade-oracle), binutils for objdump.
set -euo pipefail
cd "$(dirname "$0")/.."

# shellcheck source=scripts/lib.sh
source scripts/lib.sh

need_apt=()
for pkg in libgmp-dev libmpfr-dev m4 pkg-config; do
    dpkg -s "$pkg" >/dev/null 2>&1 || need_apt+=("$pkg")
done
command -v objdump >/dev/null 2>&1 || need_apt+=(binutils)
if [ ${#need_apt[@]} -gt 0 ]; then
    apt_install "${need_apt[@]}"
fi

# ROS 1 from Debian, for the ROS fleet test (python/tests/test_ros.py).
bash scripts/install-ros.sh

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
