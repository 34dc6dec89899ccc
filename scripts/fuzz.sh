#!/usr/bin/env bash
# Fuzzes the decision, scenario and swarm entry points and the C ABI (c_abi: raw bytes into
# every struct of crates/intervade-c) with cargo-fuzz (libFuzzer, nightly, AddressSanitizer),
# each for a fixed number of executions, and prints per target the executions, crashes
# (panics, sanitizer reports), timeouts (> 1 s) and out-of-memory.
#
#   bash scripts/fuzz.sh                  # 10^6 executions per target (the documented run)
#   bash scripts/fuzz.sh 20000 decision   # fewer, one target
#   FUZZ_SECONDS=40 bash scripts/fuzz.sh  # a time budget per target instead (CI's slice)
#   FUZZ_SECONDS=60 bash scripts/fuzz.sh 0 c_abi  # the same, one target (RUNS is then unused)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-1000000}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(decision scenario swarm c_abi)

rustup toolchain list | grep -q '^nightly' || rustup toolchain install nightly --profile minimal >/dev/null
command -v cargo-fuzz >/dev/null 2>&1 || cargo install cargo-fuzz --locked >/dev/null
# The scenario target starts from the standard scenarios, cut to a few agents.
for f in scenarios/*.toml; do
    sed -E 's/^count = [0-9]+/count = 6/' "$f" > "fuzz/seeds/scenario/$(basename "$f")"
done

budget=(-runs="$runs")
[ -n "${FUZZ_SECONDS:-}" ] && budget=(-max_total_time="$FUZZ_SECONDS")
mkdir -p fuzz/logs
status=0
for t in "${targets[@]}"; do
    mkdir -p "fuzz/corpus/$t"
    log="fuzz/logs/$t.log"
    # -timeout: an input that takes more than 1 s is a hang; -rss_limit_mb: more is an OOM.
    if cargo +nightly fuzz run --release "$t" "fuzz/corpus/$t" "fuzz/seeds/$t" -- \
        "${budget[@]}" -timeout=1 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 >"$log" 2>&1; then
        verdict="0 crashes, 0 timeouts, 0 out-of-memory"
    else
        status=1
        verdict="FAILED: $(grep -m1 -E 'ERROR: libFuzzer|panicked|ERROR: AddressSanitizer|timeout|out-of-memory' "$log" || tail -n 1 "$log")"
    fi
    done_line=$(grep -E '^Done [0-9]+ runs' "$log" | tail -n 1 || true)
    echo "fuzz $t: ${done_line:-no summary} - $verdict (log: $log)"
done
exit $status
