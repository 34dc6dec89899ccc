#!/usr/bin/env bash
# Runs every test of the project. Installs what a fresh machine lacks first:
# GMP/MPFR for the `inari` interval oracle (a dev-dependency of the core's tests).
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
for pkg in libgmp-dev libmpfr-dev m4 pkg-config; do
    dpkg -s "$pkg" >/dev/null 2>&1 || need_apt+=("$pkg")
done
if [ ${#need_apt[@]} -gt 0 ]; then
    echo "installing ${need_apt[*]}" >&2
    SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    $SUDO apt-get update -qq
    $SUDO DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_apt[@]}" >/dev/null
fi

# Release mode: the soundness property tests check 10^5 samples and are slow unoptimised.
cargo test --workspace --release
# The C ABI: header current, C and C++ examples built with -Werror and run, the
# allocation-free Cortex-M4F probe.
bash scripts/test-c.sh
# The Python package: built into a venv with pip (maturin), then its pytest suite.
bash scripts/test-python.sh
