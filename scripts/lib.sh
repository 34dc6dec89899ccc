# Shell functions the test scripts share (sourced, not run): Debian packages as root or
# through sudo, and the check that a shipped binary runs on baseline x86-64.

# apt_install PKG...: Debian packages, as root directly, otherwise through sudo; without
# either, says which packages to install and fails.
apt_install() {
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1; then
            sudo=(sudo)
        else
            echo "error: missing system packages: $*" >&2
            echo "       install them as root (Debian): apt-get install -y $*" >&2
            exit 1
        fi
    fi
    if ! command -v apt-get >/dev/null 2>&1; then
        echo "error: missing system packages: $* (Debian names); no apt-get here: install them with the system's package manager" >&2
        exit 1
    fi
    echo "installing $*" >&2
    "${sudo[@]}" apt-get update -qq
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null
}

# no_avx NAME FILE: FILE, a binary the project ships, runs on baseline x86-64: it has no AVX
# (ymm) or FMA (vfmadd) instruction except in the variants that dependencies pick at run time
# by CPUID (functions named *avx* or *fma_with_fma*: memchr, rand_chacha, crc32fast,
# simd-adler32, ab_glyph_rasterizer, libm's and compiler_builtins' fma). A build with
# `-C target-cpu=haswell` has them everywhere (the CLI then had ~19 000, against ~400 in
# those variants). Only the oracle package is built with AVX + FMA.
no_avx() {
    local name="$1" file="$2" dis
    if [ ! -f "$file" ]; then
        echo "error: $name: $file was not built" >&2
        exit 1
    fi
    dis=$(mktemp)
    if ! objdump -d --no-show-raw-insn "$file" >"$dis"; then
        rm -f "$dis"
        echo "error: objdump -d $file failed" >&2
        exit 1
    fi
    if ! awk -v name="$name" -v file="$file" '
        /^[0-9a-f]+ <.*>:$/ { fn = substr($2, 2, length($2) - 3); next }
        /ymm|vfmadd/ {
            if (fn ~ /avx|fma_with_fma/) { dispatched++; next }
            other++
            if (!(fn in bad)) { bad[fn] = 1; nbad++; if (nbad <= 10) list = list "\n    " fn }
        }
        END {
            if (other) {
                printf "error: %s (%s) has %d AVX/FMA instructions (ymm|vfmadd) in %d functions that are not runtime-dispatched variants (it would crash on a CPU without AVX2; is -C target-cpu set in RUSTFLAGS or a .cargo/config.toml?):%s\n", name, file, other, nbad, list > "/dev/stderr"
                exit 1
            }
            printf "ok - %s is baseline x86-64: no ymm/vfmadd in %s outside runtime-dispatched variants (%d there)\n", name, file, dispatched
        }' "$dis"; then
        rm -f "$dis"
        exit 1
    fi
    rm -f "$dis"
}
