#!/usr/bin/env bash
# The Python package's tests on a fresh machine: a virtualenv, the build and test tools,
# `pip install ./python` (maturin builds crates/intervade-py in release mode), then pytest
# on python/tests (which also runs every example in examples/python/).
#
#   bash scripts/test-python.sh            # venv in .venv (reused if present)
#   INTERVADE_VENV=/tmp/venv bash scripts/test-python.sh
set -euo pipefail
cd "$(dirname "$0")/.."

# shellcheck source=scripts/lib.sh
source scripts/lib.sh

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
# eclipse-zenoh: the Python robot node's transport, the same zenoh release as the Rust nodes'.
# mujoco: the physics world (intervade.physics; 3.3.7 is the version measured, 4.x does not
# install here).
"$py" -m pip install -q "maturin==1.16.0" numpy pytest hypothesis matplotlib "eclipse-zenoh==1.10.2" "mujoco==3.3.7"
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
# The built extension runs on any x86-64 CPU (no_avx in scripts/lib.sh).
if [ "$(uname -m)" = x86_64 ]; then
    no_avx "the Python extension" "$("$py" -c 'import intervade._native as m; print(m.__file__)')"
fi
# From the repository root, so that `import intervade` is the installed package, not the
# source folder python/intervade (which has no native module).
MPLBACKEND=Agg "$py" -m pytest python/tests -q "$@"
