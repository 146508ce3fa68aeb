#!/usr/bin/env bash
# Every operation checkable in every convention a subject can declare (issue 18).
# A protocol subject written separately for each convention
# (tests/adapters/convention_subject.py) is checked on the level-1 vectors:
#  1. correct, it passes, and product, error_quaternion, rotate, to_matrix and
#     from_matrix are each "checked" on at least 74 tests (the smallest group
#     they have: from_matrix scalar_last) in the JPL convention
#     shuster,passive,scalar_last and in hamilton,passive,scalar_last and
#     shuster,active,scalar_last (before issue 18 they had 0 tests there), and in
#     the scalar-first forms whose native Shuster / passive groups cross-check the
#     derived ones;
#  2. a Hamilton product declared Shuster (or the reverse), or a transposed
#     matrix, is named by the convention probe in one line (exit 2), and with
#     --no-probe fails product / to_matrix on the vectors (exit 1), in every
#     one of those conventions;
#  3. an operation the subject answers with no test for its convention makes
#     check exit 2 and name it (stderr, JSON, JUnit);
#  4. the plain-Python example (scalar first) declared scalar_last: one line
#     naming the storage, exit 2;
#  5. a convention declared in the greeting is used, and must agree with
#     --convention;
#  6. contracts (--contract, or contract=SPEC in the greeting): the tests
#     outside are reported apart, not judged; too few inside is exit 2.
# Usage: convention_derivation_test.sh QUATREF_BINARY SOURCE_DIR
set -uo pipefail
quatref="$1"; src="$2"
subject="$src/tests/adapters/convention_subject.py"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fail=0
say_fail() { echo "FAIL: $*"; fail=1; }

# status_of JSON OP -> "checked N" | "subject lacks it 0" | ...; failed_of JSON OP -> failures
status_of() { python3 -c "
import json,sys
d=json.load(open(sys.argv[1]))
for o in d['operations']:
    if o['operation']==sys.argv[2]: print(o['status'], o['tests'])" "$1" "$2"; }
failed_of() { python3 -c "
import json,sys
d=json.load(open(sys.argv[1]))
print(sum(c['failed'] for c in d['cells'] if c['flag']=='*' and c['operation'].split(' [')[0]==sys.argv[2]))" "$1" "$2"; }

for conv in shuster,passive,scalar_last hamilton,passive,scalar_last shuster,active,scalar_last \
            shuster,passive,scalar_first hamilton,active,scalar_last; do
  IFS=, read -r product sense storage <<<"$conv"
  run() { "$quatref" check --exec "python3 $subject $product $sense $storage $*" --convention "$conv" \
            --json "$tmp/r.json" --quiet >"$tmp/out" 2>&1; }
  run; rc=$?
  [ $rc -eq 0 ] || { say_fail "$conv: a correct subject exits $rc"; cat "$tmp/out"; }
  line="$conv:"
  for op in product error_quaternion rotate to_matrix from_matrix; do
    read -r st n < <(status_of "$tmp/r.json" "$op" | sed 's/subject lacks it/lacks/; s/no tests for this convention/none/')
    [ "$st" = checked ] && [ "${n:-0}" -ge 74 ] || say_fail "$conv: $op is '$st' with ${n:-0} tests (want checked, >= 74)"
    line="$line $op $n"
  done
  [ "$(status_of "$tmp/r.json" slerp)" = "subject lacks it 0" ] || say_fail "$conv: slerp not reported as lacked"
  echo "$line"
  run() { "$quatref" check --exec "python3 $subject $product $sense $storage $*" --convention "$conv" \
            --json "$tmp/r.json" --quiet >"$tmp/out" 2>&1; }
  for broken in product matrix; do
    rm -f "$tmp/r.json"
    run --break "$broken"; rc=$?
    axis=$([ "$broken" = product ] && echo product || echo rotation)
    if [ $rc -ne 2 ] || [ "$(wc -l <"$tmp/out")" -ne 1 ] || ! grep -q "contradict its declared convention.*$axis: the answers look" "$tmp/out" \
       || [ -e "$tmp/r.json" ]; then
      say_fail "$conv --break $broken: exit $rc, want 2 and one line naming $axis, no report"; cat "$tmp/out"
    fi
    "$quatref" check --no-probe --exec "python3 $subject $product $sense $storage --break $broken" --convention "$conv" \
      --json "$tmp/r.json" --quiet >/dev/null 2>&1; rc=$?
    op=$([ "$broken" = product ] && echo product || echo to_matrix)
    n=$(failed_of "$tmp/r.json" "$op")
    if [ $rc -ne 1 ] || [ "$n" -eq 0 ]; then say_fail "$conv --break $broken --no-probe: exit $rc, $op failed $n (want 1, > 0)"
    else echo "$conv --break $broken: probe exit 2 ($(sed 's/.*convention [^:]*: //; s/ (`quatref.*//' "$tmp/out")); --no-probe exit 1, $op failed $n tests"; fi
  done
done

# 3. A file with product only in the Shuster convention, and add: a Hamilton
#    subject that answers product has no test for it.
python3 - "$src/vectors/product.json" "$src/vectors/algebra.json" "$tmp/only_shuster.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1])); a = json.load(open(sys.argv[2]))
p["groups"] = [g for g in p["groups"] if g["convention"]["product"] == "shuster"] + \
              [g for g in a["groups"] if g["operation"] == "add" and g["convention"].get("storage") == "scalar_first"
               and "precision" not in g["convention"]]
json.dump(p, open(sys.argv[3], "w"))
PY
"$quatref" check --exec "python3 $subject hamilton active scalar_first" --convention hamilton,active,scalar_first \
  --vectors "$tmp/only_shuster.json" --json "$tmp/n.json" --junit "$tmp/n.xml" --quiet >"$tmp/out" 2>&1; rc=$?
if [ $rc -ne 2 ]; then say_fail "no tests for this convention: exit $rc, want 2"; cat "$tmp/out"; fi
grep -q "no tests for this convention (hamilton/active/scalar_first).*: product$" "$tmp/out" \
  || { say_fail "stderr does not name product"; cat "$tmp/out"; }
[ "$(status_of "$tmp/n.json" product)" = "no tests for this convention 0" ] || say_fail "JSON: product not 'no tests'"
[ "$(status_of "$tmp/n.json" add | cut -d' ' -f1)" = checked ] || say_fail "JSON: add not checked"
grep -q '<testcase classname="coverage" name="product"><failure message="no tests for this convention' "$tmp/n.xml" \
  || say_fail "JUnit: no failing coverage case for product"
[ $fail -eq 0 ] && echo "no tests for this convention: exit 2, named in stderr, JSON and JUnit"

# 5. A convention declared in the greeting: used without --convention, and
#    a --convention that says otherwise is refused naming both (exit 2).
"$quatref" check --exec "python3 $subject shuster passive scalar_last --greet" --json "$tmp/g.json" --quiet >"$tmp/out" 2>&1; rc=$?
if [ $rc -ne 0 ] || [ "$(status_of "$tmp/g.json" product | cut -d' ' -f1)" != checked ] \
   || ! grep -q '"storage": "scalar_last"' "$tmp/g.json"; then
  say_fail "greeting convention=shuster,passive,scalar_last not adopted: exit $rc"; cat "$tmp/out"
else echo "greeting declares shuster,passive,scalar_last: adopted, exit 0"; fi
"$quatref" check --exec "python3 $subject shuster passive scalar_last --greet" --convention hamilton,active,scalar_last \
  --quiet >"$tmp/out" 2>&1; rc=$?
if [ $rc -ne 2 ] || ! grep -q "declares convention shuster/passive/scalar_last in its greeting, but --convention says hamilton/active/scalar_last" "$tmp/out"; then
  say_fail "greeting and --convention disagree: exit $rc, want 2 naming both"; cat "$tmp/out"
else echo "greeting and --convention disagree: exit 2: $(cat "$tmp/out")"; fi

# 6. Contracts: a to_matrix right only for unit quaternions fails without a
#    contract (exit 1), passes under --contract unit:4 or its greeting's
#    contract=unit:4 with the tests outside reported apart (some of which it
#    would fail), and a contract leaving operations fewer than 20 tests is exit 2.
unit_subject="python3 $subject hamilton active scalar_first --assume-unit"
"$quatref" check --exec "$unit_subject" --quiet >/dev/null 2>&1; rc=$?
[ $rc -eq 1 ] || say_fail "--assume-unit without a contract: exit $rc, want 1"
"$quatref" check --exec "$unit_subject" --contract unit:4 --json "$tmp/c.json" >"$tmp/out" 2>&1; rc=$?
read -r contract outside would_fail judged < <(python3 -c "
import json,sys; d=json.load(open(sys.argv[1]))
o=[c for c in d['outside_contract'] if c['flag']=='*']
print(d['contract'], sum(c['run'] for c in o), sum(c['failed'] for c in o), d['tests_run'])" "$tmp/c.json")
if [ $rc -ne 0 ] || [ "$contract" != unit:4 ] || [ "$outside" -eq 0 ] || [ "$would_fail" -eq 0 ] \
   || ! grep -q "outside the contract (unit:4): $outside tests run" "$tmp/out"; then
  say_fail "--contract unit:4: exit $rc, contract $contract, outside $outside, would fail $would_fail"
else echo "--contract unit:4: exit 0; $judged tests judged, $outside outside the contract ($would_fail would fail), reported apart"; fi
"$quatref" check --exec "$unit_subject --greet" --quiet >/dev/null 2>&1; rc=$?
[ $rc -eq 0 ] || say_fail "greeting contract=unit:4: exit $rc, want 0"
"$quatref" check --exec "$unit_subject" --contract unit:0,finite,moderate --quiet >"$tmp/out" 2>&1; rc=$?
if [ $rc -ne 2 ] || ! grep -q "leaves fewer than 20 in-contract tests for: .*to_matrix (6 in contract" "$tmp/out"; then
  say_fail "a contract leaving too few tests: exit $rc, want 2 naming to_matrix"; cat "$tmp/out"
else echo "a contract leaving too few tests: exit 2 ($(cut -c1-140 "$tmp/out")...)"; fi

# 4. A wrong declaration is named, not drowned.
"$quatref" check --exec "python3 $src/tools/adapters/python_example.py" --convention hamilton,active,scalar_last \
  >"$tmp/out" 2>&1; rc=$?
if [ $rc -ne 2 ] || [ "$(wc -l <"$tmp/out")" -ne 1 ] \
   || ! grep -q "storage: the answers look scalar_first; declared scalar_last" "$tmp/out"; then
  say_fail "python_example declared scalar_last: exit $rc, want 2 and one line naming the storage"; cat "$tmp/out"
else
  echo "python_example declared scalar_last: exit 2: $(cat "$tmp/out")"
fi
exit $fail
