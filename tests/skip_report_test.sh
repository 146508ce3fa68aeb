#!/usr/bin/env bash
# skip_report_test.sh SOURCE_DIR
#
# tools/skip-report on a made-up ctest run with two skips (one GTEST_SKIP, one
# SKIP_RETURN_CODE): it names both with their reasons; with --allowed, a list
# that allows both exits 0, a list with one entry removed exits 1 naming the
# test that is no longer allowed, a line without a reason exits 2; and the
# committed .ci/allowed-skips is well formed.
set -uo pipefail
src="$1"
report="$src/tools/skip-report"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$dir/Testing/Temporary"
cat >"$dir/ctest-output.txt" <<'OUT'
100% tests passed, 0 tests failed out of 3

The following tests did not run:
	 12 - Subjects/Adapter.SlerpHalfwayAndAngleBetween/kdl  # GetParam() = "kdl" (Skipped)
	 40 - vectors.adapter_threejs (Skipped)
OUT
cat >"$dir/Testing/Temporary/LastTest.log" <<'LOG'
12/40 Test: Subjects/Adapter.SlerpHalfwayAndAngleBetween/kdl  # GetParam() = "kdl"
Output:
----------------------------------------------------------
[ RUN      ] Subjects/Adapter.SlerpHalfwayAndAngleBetween/kdl
tests/support/must_check.hpp:38: Skipped
kdl has none of the operations this test checks: angle_between, slerp
[  SKIPPED ] Subjects/Adapter.SlerpHalfwayAndAngleBetween/kdl (0 ms)
<end of output>
"Subjects/Adapter.SlerpHalfwayAndAngleBetween/kdl" end time: Dec 22 10:00 UTC
40/40 Test: vectors.adapter_threejs
Output:
----------------------------------------------------------
skip: no node
<end of output>
"vectors.adapter_threejs" end time: Dec 22 10:00 UTC
LOG

"$report" "$dir" >"$dir/out" || fail "without --allowed: exit $?"
grep -q "^run-tests: 2 tests skipped:" "$dir/out" || { cat "$dir/out"; fail "the count"; }
grep -q "Subjects/Adapter.SlerpHalfwayAndAngleBetween/kdl: kdl has none of the operations" "$dir/out" || { cat "$dir/out"; fail "the GTEST_SKIP reason"; }
grep -q "vectors.adapter_threejs: skip: no node" "$dir/out" || { cat "$dir/out"; fail "the SKIP_RETURN_CODE reason"; }

printf 'Subjects/Adapter.*/kdl  # KDL lacks them\nvectors.adapter_*  # for this test only\n' >"$dir/both"
"$report" "$dir" --allowed "$dir/both" >"$dir/out" || { cat "$dir/out"; fail "both allowed: exit $?"; }

printf 'Subjects/Adapter.*/kdl  # KDL lacks them\n' >"$dir/one"
"$report" "$dir" --allowed "$dir/one" >"$dir/out"
s=$?
[ $s -eq 1 ] || { cat "$dir/out"; fail "one entry removed: exit $s, want 1"; }
grep -q "^run-tests: unexpected skip: vectors.adapter_threejs: skip: no node" "$dir/out" || { cat "$dir/out"; fail "the unexpected skip is not named"; }
! grep -q "unexpected skip: Subjects" "$dir/out" || fail "an allowed skip was called unexpected"

printf 'vectors.adapter_*\n' >"$dir/bad"
"$report" "$dir" --allowed "$dir/bad" >"$dir/out" 2>&1
s=$?
[ $s -eq 2 ] && grep -q "bad:1: want \"PATTERN  # reason\"" "$dir/out" || { cat "$dir/out"; fail "a line without a reason: exit $s"; }

"$report" "$dir" --allowed "$src/.ci/allowed-skips" >"$dir/out" 2>&1
s=$?
[ $s -ne 2 ] || { cat "$dir/out"; fail ".ci/allowed-skips is malformed"; }
echo "skip-report: all checks passed"
