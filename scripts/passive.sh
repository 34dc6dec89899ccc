#!/usr/bin/env bash
# Passive safety against the former default (issue 14): each scenario at 200 robots on seeds
# 1-4, `bisect,paving,orca,potential-field` under `--continuation stop` (its horizon lifted to
# 2·dt + speed_max/accel_max of the robots) and `bisect` under the scenarios' former settings
# (`--continuation hold --horizon 0.5 --fallback max_clearance`, the "default" rows).
# The JSON rows go to out/passive/SCENARIO/{stop,default}-seedK.json; then one markdown table
# per scenario (scripts/passive-table.py) in out/passive/passive.md, also printed.
# PASSIVE_BIN runs that binary (a copy, so that rebuilding does not change a long run).
# The whole matrix takes hours on 2 cores; a slice:
#   PASSIVE_SCENARIOS=pedestrians PASSIVE_SEEDS=1 PASSIVE_AGENTS=40 PASSIVE_STEPS=200 bash scripts/passive.sh
# PASSIVE_METHODS sets the methods run under stop, PASSIVE_PART names their file apart
# (stop-PART-seedK.json), PASSIVE_DEFAULT=0 leaves out the default runs, PASSIVE_TABLE=0 the
# table (for runs split across processes: scripts/passive-table.py out/passive SCENARIO...).
set -euo pipefail
cd "$(dirname "$0")/.."
scenarios=${PASSIVE_SCENARIOS:-intruders predictable mixed pedestrians intruders-fast}
seeds=${PASSIVE_SEEDS:-1 2 3 4}
agents=${PASSIVE_AGENTS:-200}
steps=(); [ -n "${PASSIVE_STEPS:-}" ] && steps=(--steps "$PASSIVE_STEPS")
bin=${PASSIVE_BIN:-target/release/intervade}
[ -n "${PASSIVE_BIN:-}" ] || cargo build --release -q -p intervade-cli
out=out/passive
for s in $scenarios; do
    mkdir -p "$out/$s"
    for k in $seeds; do
        echo "passive: $s seed $k" >&2
        "$bin" compare "$s" --agents "$agents" --seed "$k" "${steps[@]}" --json \
            --methods "${PASSIVE_METHODS:-bisect,paving,orca,potential-field}" --continuation stop \
            > "$out/$s/stop${PASSIVE_PART:+-$PASSIVE_PART}-seed$k.json"
        [ "${PASSIVE_DEFAULT:-1}" = 0 ] && continue
        "$bin" compare "$s" --agents "$agents" --seed "$k" "${steps[@]}" --json \
            --methods bisect --continuation hold --horizon 0.5 --fallback max_clearance \
            > "$out/$s/default-seed$k.json"
    done
done
[ "${PASSIVE_TABLE:-1}" = 0 ] && exit 0
# shellcheck disable=SC2086 # the lists are words
python3 scripts/passive-table.py "$out" $scenarios | tee "$out/passive.md"
