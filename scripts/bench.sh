#!/usr/bin/env bash
# What a step costs (issue 11): `sphere` (RVO2-3D's Sphere swap) at 200, 812, 2,000 and
# 5,000 robots with bisect and ORCA through the simulator, beside the ORCA crate's own loop
# (intervade_sim::run_reference_orca), on 1 and 2 threads; then `sphere-limited` at 812 (the
# p99 tail), then the core's criterion benchmark (the decision beside ORCA on one
# neighbourhood). Writes out/bench/*.md and prints one table per part. About 25 minutes on
# this project's 2-core machine; run it on an otherwise idle machine and read ratios.
#
#   bash scripts/bench.sh                 # everything
#   BENCH_AGENTS=200,812 bash scripts/bench.sh   # fewer sizes
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p intervade-cli
bin=target/release/intervade
out=out/bench
mkdir -p "$out"
agents=${BENCH_AGENTS:-200,812,2000,5000}
"$bin" bench sphere --agents "$agents" --methods bisect,orca --threads 1,2 --out "$out/sphere"
"$bin" bench sphere-limited --agents 812 --methods bisect,orca --threads 1 --no-reference --out "$out/sphere-limited"
cargo bench -q -p intervade --bench decide -- --warm-up-time 2 --measurement-time 5 2>&1 | tee "$out/core.txt" |
    grep -E "^[a-z].*|time:" || true
echo "wrote $out/sphere/bench.md, $out/sphere-limited/bench.md, $out/core.txt"
