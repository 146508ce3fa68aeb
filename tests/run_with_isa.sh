#!/bin/sh
# Runs a command with QUATREF_FAST_ISA=<isa> (the batch kernels of
# impl/src/batch/), or exits 77 — ctest's SKIP_RETURN_CODE for the tests
# that use it — when this CPU cannot run them (the flags the library itself
# asks for, batch::isa_supported, read from /proc/cpuinfo).
#
# usage: run_with_isa.sh portable|avx2|avx512 <command> [args...]
set -eu
isa=$1
shift
case $isa in
    portable) need= ;;
    avx2) need="avx2 fma" ;;
    avx512) need="avx512f avx512dq avx512vl avx512bw avx512cd fma" ;;
    *) echo "run_with_isa.sh: unknown ISA '$isa' (portable, avx2, avx512)" >&2; exit 2 ;;
esac
flags=$(grep -m1 '^flags' /proc/cpuinfo 2>/dev/null || true)
for f in $need; do
    case " $flags " in
        *" $f "*) ;;
        *) echo "skipped: this CPU (or /proc/cpuinfo) lacks $f, needed for QUATREF_FAST_ISA=$isa"; exit 77 ;;
    esac
done
QUATREF_FAST_ISA=$isa exec "$@"
