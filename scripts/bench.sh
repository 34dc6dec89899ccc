#!/usr/bin/env bash
# What a step costs (issue 11): `sphere` (RVO2-3D's Sphere swap) at 200, 812, 2,000 and
# 5,000 robots with bisect and ORCA through the simulator, beside the ORCA crate's own loop
# (intervade_sim::run_reference_orca), on 1 and 2 threads; then `sphere-limited` at 812 (the
# p99 tail), `swarm-100k` at 1,000, 10,000 and 100,000 robots for 20 steps on 2 threads (the
# time of a step against its dt, the memory, the growth exponent), then the core's criterion
# benchmark (the decision beside ORCA on one neighbourhood). Writes out/bench/*.md and prints
# one table per part. About 40 minutes on this project's 2-core machine; run it on an
# otherwise idle machine and read ratios. The sphere runs get a 4,000-step budget: at 5,000
# robots the crowd at the centre takes more than the scenario's 2,400 steps to clear.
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
"$bin" bench sphere --agents "$agents" --methods bisect,orca --threads 1,2 --steps 4000 --out "$out/sphere"
"$bin" bench sphere-limited --agents 812 --methods bisect,orca --threads 1 --no-reference --out "$out/sphere-limited"
"$bin" bench swarm-100k --agents 1000,10000,100000 --steps 20 --methods bisect,orca --threads 2 --out "$out/swarm-100k"
cargo bench -q -p intervade --bench decide -- --warm-up-time 2 --measurement-time 5 2>&1 | tee "$out/core.txt" |
    grep -E "^[a-z].*|time:" || true
echo "wrote $out/sphere/bench.md, $out/sphere-limited/bench.md, $out/swarm-100k/bench.md, $out/core.txt"
