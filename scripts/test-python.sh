#!/usr/bin/env bash
# The Python package's tests on a fresh machine: a virtualenv, the build and test tools,
# `pip install ./python` (maturin builds crates/intervade-py in release mode), then pytest
# on python/tests (which also runs every example in examples/python/).
#
#   bash scripts/test-python.sh            # venv in .venv (reused if present)
#   INTERVADE_VENV=/tmp/venv bash scripts/test-python.sh
set -euo pipefail
cd "$(dirname "$0")/.."

venv="${INTERVADE_VENV:-.venv}"
python="${PYTHON:-python3}"
if [ ! -x "$venv/bin/python" ]; then
    if ! "$python" -m venv "$venv"; then
        # Debian's python3 needs python3-venv for `-m venv`.
        SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
        $SUDO apt-get update -qq
        $SUDO DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv >/dev/null
        "$python" -m venv "$venv"
    fi
fi
py="$venv/bin/python"
# maturin's build hook runs `maturin` from PATH: the venv's.
export PATH="$(cd "$venv" && pwd)/bin:$PATH"
"$py" -m pip install -q --upgrade pip
"$py" -m pip install -q "maturin==1.16.0" numpy pytest hypothesis matplotlib
# The package itself, built from source with the maturin just installed.
"$py" -m pip install -q --no-build-isolation --force-reinstall --no-deps ./python
"$py" -c 'import intervade, sys; print(f"intervade {intervade.__version__} from {intervade.__file__}", file=sys.stderr)'
# From the repository root, so that `import intervade` is the installed package, not the
# source folder python/intervade (which has no native module).
MPLBACKEND=Agg "$py" -m pytest python/tests -q "$@"
