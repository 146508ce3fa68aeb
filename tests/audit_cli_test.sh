#!/usr/bin/env bash
# audit_cli_test.sh QUATREF SOURCE_DIR
#
# `quatref audit` end to end on the protocol example adapter in its
# scalar-last mode, declared as nothing (so scalar_first by default): the
# fingerprint must find the storage order on the wire, say that it differs
# from the declaration, and check the adapter in the probed order, where it
# passes everything it implements. Also the usage errors (exit 2) and an
# unwritable output folder (exit 2, nothing written).
set -uo pipefail
quatref="$1"
src="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$quatref" audit --exec "/usr/bin/python3 $src/tools/adapters/python_example.py --scalar-last" --out "$out/r" >"$out/log" 2>&1
status=$?
[ $status -eq 0 ] || { cat "$out/log"; fail "audit --exec exited $status"; }
for f in audit.json audit.md audit.html; do [ -s "$out/r/$f" ] || fail "$f not written"; done
/usr/bin/python3 - "$out/r/audit.json" <<'PY' || exit 1
import json, sys
d = json.load(open(sys.argv[1]))
assert d["format"] == "quatref-audit/1", d["format"]
(lib,) = d["libraries"]
fp = lib["fingerprint"]
traits = {t["trait"]: t["value"] for t in fp["traits"]}
assert traits["storage"] == "scalar_last", traits
assert traits["product"] == "hamilton" and traits["rotation"] == "active", traits
assert fp["convention"]["storage"] == "scalar_last", fp["convention"]
assert not fp["consistent"] and any("storage probed scalar_last, declared scalar_first" in p for p in fp["problems"]), fp
assert any(f["class"] == "convention" and "storage probed scalar_last" in f["summary"] for f in lib["findings"]), lib["findings"]
ops = [o for o in lib["operations"] if o["available"]]
assert len(ops) >= 5, [o["operation"] for o in ops]
failed = sum(o["failed"] for o in ops)
run = sum(o["run"] for o in ops)
assert run > 500 and failed == 0, (run, failed)  # the example implements 6+ operations of ~100+ tests each
assert lib["properties"]["failed"] == 0 and lib["properties"]["passed"] > 0, lib["properties"]
assert any(r["library"] == lib["name"] for r in d["summary"])
print("audit --exec: storage probed scalar_last; %d tests in %d operations, 0 failed" % (run, len(ops)))
PY

"$quatref" audit --lib no-such-library --out "$out/x" >/dev/null 2>"$out/err"; s=$?
[ $s -eq 2 ] && grep -q "unknown library 'no-such-library'" "$out/err" || fail "unknown library: exit $s, $(cat "$out/err")"
"$quatref" audit --out "$out/x" >/dev/null 2>"$out/err"; s=$?
[ $s -eq 2 ] && grep -q "exactly one of --lib NAME (repeatable), --exec 'COMMAND' or --all" "$out/err" || fail "no target: exit $s"
"$quatref" audit --lib fast --lib fast --out "$out/x" >/dev/null 2>"$out/err"; s=$?
[ $s -eq 2 ] && grep -q -- "--lib fast given twice" "$out/err" || fail "--lib twice: exit $s, $(cat "$out/err")"
"$quatref" audit --lib eigen --all >/dev/null 2>"$out/err"; s=$?
[ $s -eq 2 ] || fail "--lib with --all: exit $s"
"$quatref" audit --exec 'exit 3' --out "$out/x" >/dev/null 2>"$out/err"; s=$?
[ $s -eq 2 ] || fail "a subject that does not start: exit $s, $(cat "$out/err")"
[ ! -e "$out/x/audit.json" ] || fail "a failed audit left a report"
touch "$out/file"
"$quatref" audit --exec "/usr/bin/python3 $src/tools/adapters/python_example.py" --out "$out/file/sub" >/dev/null 2>"$out/err"; s=$?
[ $s -eq 2 ] && grep -q "cannot create the folder" "$out/err" || fail "unwritable output: exit $s, $(cat "$out/err")"
# A stored report renders again from its JSON alone; a file that is not a report is refused.
"$quatref" audit --render "$out/r/audit.json" --out "$out/rr" >/dev/null 2>"$out/err" || fail "--render: $(cat "$out/err")"
cmp -s "$out/r/audit.md" "$out/rr/audit.md" || fail "--render made a different audit.md from the same JSON"
grep -q '<svg class="plot"' "$out/rr/audit.html" || fail "--render drew no plot"
echo '{"format": "something-else"}' > "$out/bad.json"
"$quatref" audit --render "$out/bad.json" --out "$out/rb" >/dev/null 2>"$out/err"; s=$?
[ $s -eq 2 ] && grep -q "quatref-audit/1" "$out/err" || fail "--render of a non-report: exit $s, $(cat "$out/err")"
# Level 2 with several libraries: those of one convention share each shard,
# and a library's report is the same as when it runs alone (the shard plan
# depends on --count and --seed only).
level2_libraries=no
if "$quatref" audit --list | grep -q "^ceres .*available$" && "$quatref" audit --list | grep -q "^kdl .*available$"; then
    level2_libraries=yes
    # (100 cases per law, not level 2's 10^4: what is compared here is the
    # shard plan, not the laws; under the sanitizers 10^4 took 6 minutes.)
    QUATREF_PROPERTY_CASES=100 "$quatref" audit --lib kdl --lib ceres --level 2 --count 40 --out "$out/l2both" >/dev/null 2>"$out/err" || fail "level 2, two libraries: $(cat "$out/err")"
    QUATREF_PROPERTY_CASES=100 "$quatref" audit --lib ceres --level 2 --count 40 --out "$out/l2one" >/dev/null 2>"$out/err" || fail "level 2, one library: $(cat "$out/err")"
    python3 - "$out/l2both/audit.json" "$out/l2one/audit.json" <<'PY' || fail "level 2: ceres's report differs when audited with kdl"
import json, sys
both = {l["name"]: l for l in json.load(open(sys.argv[1]))["libraries"]}
one = json.load(open(sys.argv[2]))["libraries"][0]
assert list(both) == ["kdl", "ceres"], list(both)
assert both["ceres"] == one
assert sum(o.get("run", 0) for o in one["operations"]) > 0
PY
fi
# Without both libraries that block did not run: the test says so as a skip
# (77, ctest's SKIP_RETURN_CODE), not as a pass.
if [ "$level2_libraries" = no ]; then
    echo "skipped: the level-2 block needs the subjects ceres and kdl (the rest passed)"
    exit 77
fi
echo "audit CLI: all checks passed"
