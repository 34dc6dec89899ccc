#!/usr/bin/env bash
# Miri over the C ABI's tests (issue 10): `cargo +nightly miri test -p intervade-c`, which
# checks crates/intervade-c (and whatever of the core and the swarm its tests reach) for
# undefined behaviour: Stacked Borrows aliasing violations (the workspace split), invalid
# values (a `bool` or enum read out of C memory), out-of-bounds or uninitialised reads,
# data races between threads (the busy flags).
#
# Two passes:
# 1. Stacked Borrows (Miri's default) over every test, but those that run a swarm decision
#    on rayon's thread pool: rayon's crossbeam-epoch is known not to pass Stacked Borrows
#    (an intrusive list that casts an entry back to its container; crossbeam-rs/crossbeam
#    #545 and #878, "epoch is not compatible with SB but compatible with TB", PR #996);
# 2. Tree Borrows (`-Zmiri-tree-borrows`, which crossbeam-epoch passes) over those, with
#    `-Zmiri-ignore-leaks`: rayon's global pool keeps its threads (and their memory) until
#    the process exits, which Miri otherwise reports as threads left running.
#
# Installs the nightly toolchain and its miri and rust-src components if missing. Tests Miri
# cannot run at all (FFI into libc, threads on caller-provided stacks, cbindgen over the
# source tree, loops of thousands of decisions) carry `#[cfg_attr(miri, ignore = "reason")]`
# and are listed with their reasons at the end. Under Miri the core's libm is built without
# its x86 code paths (crates/intervade-c/Cargo.toml, `[target.'cfg(miri)'.dependencies]`).
#
# Usage: bash scripts/miri.sh [test harness arguments, e.g. a name filter or --exact NAME]
# Environment: MIRI_TOOLCHAIN (default nightly); MIRIFLAGS is added to both passes.
# Logs: target/miri/stacked-borrows.log, target/miri/tree-borrows.log.
set -uo pipefail
cd "$(dirname "$0")/.."

toolchain="${MIRI_TOOLCHAIN:-nightly}"
if ! rustup run "$toolchain" rustc -V >/dev/null 2>&1; then
    rustup toolchain install "$toolchain" --profile minimal || exit 1
fi
installed=$(rustup component list --installed --toolchain "$toolchain" 2>/dev/null)
if ! grep -q '^miri' <<<"$installed" || ! grep -q '^rust-src' <<<"$installed"; then
    rustup component add miri rust-src --toolchain "$toolchain" || exit 1
fi
cargo "+$toolchain" miri setup >/dev/null 2>&1 || cargo "+$toolchain" miri setup || exit 1

# The tests that decide a swarm on rayon's pool (intervade_swarm_decide), Tree Borrows only.
rayon_tests=(
    null_pointers_are_reported_on_their_parameter
    nan_negative_and_unknown_codes_name_their_field
    unknown_ids_indices_and_handles_are_reported
)
skips=()
for t in "${rayon_tests[@]}"; do skips+=(--skip "$t"); done

mkdir -p target/miri
echo "# $(cargo "+$toolchain" miri --version 2>/dev/null || echo miri), $(rustc "+$toolchain" -V)"
overall=0
total_p=0 total_f=0 total_i=0 total_aborted=0
# run NAME MIRIFLAGS TEST-ARGS...: one pass, its log in target/miri/NAME.log.
run() {
    local name="$1" flags="$2"
    shift 2
    local log="target/miri/$name.log" start status
    start=$(date +%s)
    echo "## $name (MIRIFLAGS='$flags')"
    MIRIFLAGS="$flags" cargo "+$toolchain" miri test -p intervade-c --no-fail-fast "$@" 2>&1 | tee "$log"
    status=${PIPESTATUS[0]}
    local binaries results p f i
    binaries=$(grep -cE '^ *(Running|Doc-tests) ' "$log")
    results=$(grep -c '^test result:' "$log")
    read -r p f i < <(awk '/^test result:/ {
        for (k = 1; k < NF; k++) { if ($(k+1) ~ /^passed/) p += $k; if ($(k+1) ~ /^failed/) f += $k; if ($(k+1) ~ /^ignored/) g += $k }
    } END { print p + 0, f + 0, g + 0 }' "$log")
    # A binary whose run Miri aborted (undefined behaviour found) prints no result line.
    local aborted=$((binaries - results))
    echo "## $name: $p passed, $f failed, $i ignored or skipped-filtered, $aborted binaries aborted, $(($(date +%s) - start)) s (exit $status)"
    total_p=$((total_p + p)) total_f=$((total_f + f)) total_i=$((total_i + i)) total_aborted=$((total_aborted + aborted))
    [ "$status" -ne 0 ] && overall=1
}

start=$(date +%s)
run stacked-borrows "${MIRIFLAGS:-}" -- "${skips[@]}" "$@"
# Only tests/swarm_abi.rs has them.
run tree-borrows "-Zmiri-tree-borrows -Zmiri-ignore-leaks ${MIRIFLAGS:-}" --test swarm_abi -- "${rayon_tests[@]}" "$@"
elapsed=$(($(date +%s) - start))

echo
echo "# ignored under Miri (#[cfg_attr(miri, ignore)]):"
grep -hE '^test .* \.\.\. ignored, ' target/miri/stacked-borrows.log | sed 's/^test /#   /' | sort -u
echo "# miri: $total_p passed, $total_f failed, $total_aborted binaries aborted by undefined behaviour, in ${elapsed} s"
[ "$overall" -eq 0 ] && [ "$total_aborted" -eq 0 ] && echo "# miri: clean" || echo "# miri: FAILED"
exit "$overall"
