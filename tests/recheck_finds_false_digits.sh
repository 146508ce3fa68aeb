#!/usr/bin/env bash
# The independent recheck can fail: on five tests kept from the level-1 files
# of commit e777e76 (before issue 16, tests/data/pre_issue16/), each with a
# false stored digit of a different class, it must exit 1 and name each test
# and the field that is false.
# Usage: recheck_finds_false_digits.sh <source dir>
set -uo pipefail
src=$1
out=$(/usr/bin/python3 "$src/tests/recheck_vectors.py" "$src/tests/data/pre_issue16" --jobs 1)
status=$?
[ "$status" -eq 1 ] || { echo "$out"; echo "FAIL: exit $status, want 1 (disagreements found)"; exit 1; }
fail=0
expect() {  # id field: one disagreement line names both
  grep -q "$1 .*| $2" <<<"$out" || { echo "FAIL: no disagreement '$2' for test $1"; fail=1; }
}
expect 92816c0dc13f43ba 'q\[2\] exact digits'        # error_quaternion: residue -2^-205 for an exact 0
expect 92816c0dc13f43ba 'q\[2\] expected rounding'
expect 60eede7a7b62b859 'angles\[2\] exact digits'   # matrix_to_euler: gimbal lock missed
expect 60eede7a7b62b859 'scale'
expect a85641f63510cf0d 'q\[1\] exact digits'        # from_euler: residue -1.85e-68 for an exact 0
expect 81f8865a7164f78f 'q\[0\] exact digits'        # log: ln|q| of a near-unit q, 20 digits off
expect b8e0d482119a5a21 'q\[0\] exact digits'        # exp: "0" stored for e^(-2^475) (...)
grep -q "compared 5 tests: 5 disagree" <<<"$out" || { echo "FAIL: want 5 of 5 tests disagreeing"; fail=1; }
[ $fail -eq 0 ] && echo "the recheck finds the false digit of each of the five tests" || echo "$out"
exit $fail
