#!/usr/bin/env bash
# gate_mutants_test.sh QUATREF SOURCE_DIR
#
# The gate can fail, and says why (issue 17): `quatref gate` with a built-in
# subject broken on purpose (QUATREF_MUTANT, tools/subjects/mutants.cpp) must
# exit 1, print the subject's line as UNEXPECTED and name what broke. Three
# mutants stay under every vector budget (quatref check without --baseline
# passes them: exit 0) and only the committed baseline (impl/baselines/)
# catches them; one breaks the product outright.
set -uo pipefail
quatref="$1"
src="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# gate_fails SUBJECT MUTATION PATTERN: the gate exits 1, SUBJECT's line says
# UNEXPECTED, and the output has a line matching PATTERN.
gate_fails() {
    QUATREF_MUTANT="$1:$2" "$quatref" gate --no-audit >"$out/log" 2>&1
    local s=$?
    [ $s -eq 1 ] || { cat "$out/log"; fail "$1:$2: gate exited $s, want 1"; }
    grep -q "^$1 .*UNEXPECTED" "$out/log" || { cat "$out/log"; fail "$1:$2: the gate did not name $1 as UNEXPECTED"; }
    grep -q "$3" "$out/log" || { cat "$out/log"; fail "$1:$2: no line matching '$3'"; }
    grep -q "^QUATREF_MUTANT=$1:$2: " "$out/log" || fail "$1:$2: the gate did not say a subject is mutated"
    grep -q "^gate: FAILED" "$out/log" || fail "$1:$2: no 'gate: FAILED'"
    echo "ok: gate fails on $1:$2 ($(grep -m1 "$3" "$out/log" | sed 's/^ *//'))"
}
# under_budget SUBJECT MUTATION BASELINE: check passes every vector (exit 0)
# without the baseline, and fails (exit 1) with it.
under_budget() {
    QUATREF_MUTANT="$1:$2" "$quatref" check --impl "$1" --quiet >"$out/log" 2>&1
    local s=$?
    [ $s -eq 0 ] || { cat "$out/log"; fail "$1:$2: without a baseline check exited $s: the mutant is not under the budgets"; }
    QUATREF_MUTANT="$1:$2" "$quatref" check --impl "$1" --quiet --baseline "$src/impl/baselines/$3" >"$out/log" 2>&1
    s=$?
    [ $s -eq 1 ] || { cat "$out/log"; fail "$1:$2: with the baseline check exited $s, want 1"; }
    grep -q "^regression: " "$out/log" || fail "$1:$2: no regression line"
}

gate_fails fast to_matrix_bias_8u "regression: to_matrix .* \*: worst 3.15[0-9]* -> "
under_budget fast to_matrix_bias_8u fast.tsv
gate_fails fast rotate_bias_4u "regression: rotate .* \*: worst "
under_budget fast rotate_bias_4u fast.tsv
gate_fails fast slerp_bias_8u "regression: slerp .* \*: worst "
under_budget fast slerp_bias_8u fast.tsv
# fast-batch's baseline is its ISA's (the portable kernels run on every CPU):
# the same mutant is caught there by check.
QUATREF_FAST_ISA=portable QUATREF_MUTANT=fast-batch:to_matrix_bias_8u "$quatref" check --impl fast-batch --quiet \
    --baseline "$src/impl/baselines/fast-batch-portable.tsv" >"$out/log" 2>&1
s=$?
[ $s -eq 1 ] && grep -q "^regression: to_matrix" "$out/log" || { cat "$out/log"; fail "fast-batch:to_matrix_bias_8u: check exited $s"; }
gate_fails fast product_reversed "unexpected: .* product .*> budget"
# The mutation is refused when unknown, naming those it knows.
QUATREF_MUTANT=fast:no_such "$quatref" gate --no-audit >"$out/log" 2>&1
s=$?
[ $s -eq 2 ] && grep -q "unknown mutation (known: to_matrix_bias_8u" "$out/log" || { cat "$out/log"; fail "unknown mutation: exit $s"; }
# A baseline that is malformed, or of another subject, is an input error (exit 2), named.
printf 'not a baseline\n' >"$out/bad.tsv"
"$quatref" check --impl fast --quiet --baseline "$out/bad.tsv" >"$out/log" 2>&1
s=$?
[ $s -eq 2 ] && grep -q "bad baseline: .*bad.tsv:1: not a quatref baseline" "$out/log" || { cat "$out/log"; fail "malformed baseline: exit $s"; }
"$quatref" check --impl fast-accurate --quiet --baseline "$src/impl/baselines/fast.tsv" >"$out/log" 2>&1
s=$?
[ $s -eq 2 ] && grep -q "the baseline is of subject fast, this run of fast-accurate" "$out/log" || { cat "$out/log"; fail "another subject's baseline: exit $s"; }
sed '8s/\t[0-9.e+-]*\t[0-9.e+-]*\t/\tx\t1\t/' "$src/impl/baselines/fast.tsv" >"$out/bad.tsv"
"$quatref" check --impl fast --quiet --baseline "$out/bad.tsv" >"$out/log" 2>&1
s=$?
[ $s -eq 2 ] && grep -q "bad.tsv:8: want a count, got \"x\"" "$out/log" || { cat "$out/log"; fail "a bad number: exit $s"; }
# --write-baseline writes what --baseline then accepts with no regression.
"$quatref" check --impl fast --quiet --write-baseline "$out/new.tsv" >/dev/null 2>&1 || fail "--write-baseline"
"$quatref" check --impl fast --quiet --baseline "$out/new.tsv" >"$out/log" 2>&1 || { cat "$out/log"; fail "its own baseline"; }
grep -q "cells compared, 0 regressions, 0 improvements, 0 new cells" "$out/log" || { cat "$out/log"; fail "its own baseline: not identical"; }
# And unmutated, it passes.
"$quatref" gate --no-audit >"$out/log" 2>&1 || { cat "$out/log"; fail "the gate fails unmutated"; }
echo "gate mutants: all checks passed"
