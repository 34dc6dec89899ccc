#!/usr/bin/env bash
# The physics world's sweep (docs/physics.md): MuJoCo diff-drive robots and quadrotors
# driven by intervade's Swarm; every scenario with bisect, ORCA and the potential field at
# the measured execution-error bound, then the bound at 0, 0.5, 1 and 2 times the measured
# one (and at 0 and 1 without the swarm's buffer) and three unmodelled effects. Writes out/physics-sweep/{sweep.json,tables.md,img/}
# and copies the pictures docs/physics.md shows to docs/img/physics/. About 4 minutes on 2
# shared cores.
#
#   bash scripts/physics.sh                 # venv in .venv (as scripts/test-python.sh)
#   INTERVADE_VENV=/tmp/venv bash scripts/physics.sh
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${INTERVADE_VENV:-.venv}"
py="$venv/bin/python"
if [ ! -x "$py" ]; then
    echo "error: no venv at $venv: run scripts/test-python.sh first (it builds and installs intervade)" >&2
    exit 1
fi
export PATH="$(cd "$venv" && pwd)/bin:$PATH"
# MuJoCo from PyPI; 3.3.7 is the version measured (4.x does not install here).
"$py" -c 'import mujoco' 2>/dev/null || "$py" -m pip install -q "mujoco==3.3.7"
# The installed package must hold this tree's intervade.physics.
"$py" -m pip install -q --no-build-isolation --no-deps ./python
out=out/physics-sweep
MPLBACKEND=Agg "$py" -m intervade.physics sweep --out "$out"
mkdir -p docs/img/physics
for name in diffdrive-swap-bisect diffdrive-swap-orca diffdrive-crossing-bisect diffdrive-intruders-bisect \
    quadrotor-swap-bisect quadrotor-swap-orca quadrotor-crossing-bisect quadrotor-intruders-bisect; do
    cp "$out/img/$name.png" docs/img/physics/
done
cat "$out/tables.md"
