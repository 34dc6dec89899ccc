#!/usr/bin/env bash
# The C ABI end to end: builds libintervade (static), checks that the committed header is
# what cbindgen generates, compiles the C and C++ examples (and the swarm example) with
# -Wall -Wextra -Werror against the static library, runs them (each prints "ok N - ..." per
# asserted check), builds the allocation-free library (--no-default-features) and runs the
# decision loop against it, then builds the embedded probe for a Cortex-M4F and checks that
# it links without any allocator. Prints "N passed, M failed" last; exits non-zero on any failure.
set -uo pipefail
cd "$(dirname "$0")/.."

passed=0
failed=0
out="target/test-c"
mkdir -p "$out"

pass() { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAILED - $1"; }
# check NAME COMMAND...: one check, its output kept in $out/NAME.log.
check() {
    local name="$1"
    shift
    if "$@" >"$out/$name.log" 2>&1; then pass "$name"; else fail "$name (log: $out/$name.log)"; tail -20 "$out/$name.log"; fi
}
# run_example NAME BINARY: runs it; each "ok N" line it prints is one passed check.
run_example() {
    local name="$1" bin="$2"
    if "$bin" >"$out/$name.log" 2>&1; then
        local n
        n=$(grep -c '^ok ' "$out/$name.log")
        passed=$((passed + n))
        echo "ok - $name ($n asserted checks)"
    else
        fail "$name (log: $out/$name.log)"
        tail -20 "$out/$name.log"
    fi
}

# 1. The library and its header.
check build-library cargo build -p intervade-c --release
check header-is-current cargo test -p intervade-c --release --test header
lib="target/release/libintervade_c.a"
libs=(-lpthread -ldl -lm)

# 2. The examples, strict warnings, static library.
check compile-c gcc -Wall -Wextra -Werror -I crates/intervade-c/include \
    crates/intervade-c/examples/c/decision_loop.c "$lib" "${libs[@]}" -o "$out/decision_loop_c"
run_example run-c "$out/decision_loop_c"
check compile-cpp g++ -Wall -Wextra -Werror -I crates/intervade-c/include \
    crates/intervade-c/examples/cpp/decision_loop.cpp "$lib" "${libs[@]}" -o "$out/decision_loop_cpp"
run_example run-cpp "$out/decision_loop_cpp"
# The swarm facade and the per-robot decision (feature `swarm`, in the default build).
check compile-swarm-c gcc -Wall -Wextra -Werror -I crates/intervade-c/include \
    crates/intervade-c/examples/c/swarm_loop.c "$lib" "${libs[@]}" -o "$out/swarm_loop_c"
run_example run-swarm-c "$out/swarm_loop_c"
# The header alone, as C and as C++ (no other include needed).
check header-compiles-as-c gcc -Wall -Wextra -Werror -pedantic -std=c99 -fsyntax-only -x c crates/intervade-c/include/intervade.h
check header-compiles-as-cpp g++ -Wall -Wextra -Werror -pedantic -std=c++11 -fsyntax-only -x c++ crates/intervade-c/include/intervade.h

# The allocation-free ABI alone (--no-default-features: no swarm, no intervade-swarm in the
# tree, no intervade_swarm_* symbol), with the decision loop linked against it; then the
# default library again, so that target/release holds the default build.
nostd_lib="$out/nostd/libintervade_c.a"
build_allocation_free() {
    cargo build -p intervade-c --no-default-features --release || return 1
    mkdir -p "$out/nostd" && cp "$lib" "$nostd_lib"
}
no_swarm_dependency() {
    ! cargo tree -p intervade-c --no-default-features -e normal --prefix none | grep -E '^(intervade-swarm|rayon) ' >&2
}
no_swarm_symbols() {
    [ -f "$nostd_lib" ] && ! nm -g --defined-only "$nostd_lib" 2>/dev/null | grep -E ' intervade_(swarm|robot|localiser)_' >&2
}
check build-allocation-free build_allocation_free
check allocation-free-has-no-swarm-dependency no_swarm_dependency
check allocation-free-has-no-swarm-symbols no_swarm_symbols
check compile-c-allocation-free gcc -Wall -Wextra -Werror -I crates/intervade-c/include \
    crates/intervade-c/examples/c/decision_loop.c "$nostd_lib" "${libs[@]}" -o "$out/decision_loop_c_nostd"
run_example run-c-allocation-free "$out/decision_loop_c_nostd"
check rebuild-library cargo build -p intervade-c --release

# 3. The Cortex-M4F build: no_std, allocation-free.
target="thumbv7em-none-eabihf"
rustup target add "$target" >/dev/null 2>&1 || true
check probe-builds cargo build -p intervade-embedded-probe --release --target "$target"
host=$(rustc -vV | sed -n 's/^host: //p')
lld="$(rustc --print sysroot)/lib/rustlib/$host/bin/rust-lld"
[ -x "$lld" ] || lld="$(command -v ld.lld || true)"
probe_a="target/$target/release/libintervade_embedded_probe.a"
probe_elf="$out/probe.elf"
# Linking only what probe_decide reaches; lld fails on any undefined symbol, so an image
# that needed a global allocator (__rust_alloc, __rust_alloc_error_handler, ...) fails here.
if [ -n "$lld" ]; then
    lld_cmd=("$lld")
    [[ "$lld" == *rust-lld ]] && lld_cmd+=(-flavor gnu)
    check probe-links-without-allocator "${lld_cmd[@]}" --gc-sections -e probe_decide -u probe_decide "$probe_a" -o "$probe_elf"
else
    fail "probe-links-without-allocator (no rust-lld or ld.lld found)"
fi
nm_tool=$(command -v llvm-nm || command -v arm-none-eabi-nm || ls /usr/bin/llvm-nm-* 2>/dev/null | head -1 || true)
size_tool=$(command -v arm-none-eabi-size || command -v llvm-size || ls /usr/bin/llvm-size-* 2>/dev/null | head -1 || true)
no_alloc_symbols() {
    # Neither the archive (every crate linked into it) nor the image names the alloc crate
    # or an allocator entry point.
    [ -f "$probe_a" ] && [ -f "$probe_elf" ] || return 1
    ! "$nm_tool" "$probe_a" "$probe_elf" 2>/dev/null | grep -E '__rust_alloc|__rust_dealloc|__rdl_alloc|__rg_alloc|__rust_alloc_error_handler|_ZN5alloc' >&2
}
no_alloc_dependency() {
    # The probe's normal dependency tree on the target: the core and libm only.
    local deps
    deps=$(cargo tree -p intervade-embedded-probe --target "$target" -e normal --prefix none | awk '{print $1}' | sort -u | tr '\n' ' ')
    echo "$deps"
    [ "$deps" = "intervade intervade-embedded-probe libm " ]
}
if [ -n "$nm_tool" ]; then check probe-has-no-allocator-symbols no_alloc_symbols; else fail "probe-has-no-allocator-symbols (no nm)"; fi
check probe-depends-on-core-and-libm-only no_alloc_dependency
if [ -n "$size_tool" ] && [ -f "$probe_elf" ]; then
    echo "# probe_decide image ($target, release):"
    "$size_tool" -A "$probe_elf" | grep -E '^\.(text|rodata|data|bss) ' | sed 's/^/#   /'
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
