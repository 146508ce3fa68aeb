#!/usr/bin/env bash
# The table of tools/ERRORS.md, end to end: for every class of bad input,
# `quatref` exits 2, says so in one line on stderr that names the file (and
# the line or test id where there is one), and leaves no output file behind.
# Usage: bad_input_cli_test.sh <quatref binary> <source dir> <scratch dir>
set -uo pipefail
quatref="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect NAME PATTERN CMD...: exit 2, exactly one line on stderr matching
# PATTERN (grep -E), and no $work/out.json afterwards.
expect() {
  local name="$1" pattern="$2"; shift 2
  rm -f "$work/out.json" "$work/err"
  "$@" >/dev/null 2>"$work/err"; local s=$?
  [ $s -eq 2 ] || fail "$name: exit $s, not 2 ($(head -c 300 "$work/err"))"
  [ "$(wc -l <"$work/err")" -eq 1 ] || fail "$name: $(wc -l <"$work/err") lines on stderr, not 1: $(head -c 300 "$work/err")"
  grep -qE -- "$pattern" "$work/err" || fail "$name: stderr does not match /$pattern/: $(head -c 300 "$work/err")"
  [ ! -e "$work/out.json" ] || fail "$name: left $work/out.json behind"
  ls "$work" | grep -q '\.tmp' && fail "$name: left a temporary file: $(ls "$work")"
  return 0
}
check() { "$quatref" check --impl fast --quiet --json "$work/out.json" "$@"; }
check_exec() { "$quatref" check --quiet --json "$work/out.json" --vectors "$src/vectors/norm.json" "$@"; }

# ---- vector files (fixtures made from the committed norm.json) -----------------------
python3 - "$src/vectors/norm.json" "$work" <<'PY'
import json, sys
src, work = sys.argv[1:]
text = open(src).read()
doc = json.loads(text)
first = doc["groups"][0]["tests"][0]
def put(name, s): open(f"{work}/{name}", "w").write(s)
def edited(name, f):
    d = json.loads(text); f(d); put(name, json.dumps(d))
put("empty.json", "")
put("truncated.json", text[: len(text) // 2])
put("notjson.json", "this is not JSON\n")
edited("wrongformat.json", lambda d: d.__setitem__("format", "something-else"))
edited("version2.json", lambda d: d.__setitem__("format_version", 2))
edited("noversion.json", lambda d: d.pop("format_version"))
edited("groups.json", lambda d: d.__setitem__("groups", {"not": "an array"}))
edited("noinput.json", lambda d: d["groups"][0]["tests"][0].pop("input"))
edited("shortarray.json", lambda d: d["groups"][0]["tests"][0]["input"]["a"].pop())
edited("decimal.json", lambda d: d["groups"][0]["tests"][0]["input"]["a"].__setitem__(0, "0.5"))
edited("duplicate.json", lambda d: d["groups"][0]["tests"].append(dict(first)))
edited("formattype.json", lambda d: d.__setitem__("format", 7))
edited("onlyfloat.json", lambda d: d.__setitem__("groups", [g for g in d["groups"] if g["convention"].get("precision") == "binary32"]))
open(f"{work}/first_id", "w").write(first["id"])
PY
id="$(cat "$work/first_id")"
expect "empty file" "empty\.json: not valid JSON" check --vectors "$work/empty.json"
expect "truncated file" "truncated\.json: not valid JSON.*line [0-9]+" check --vectors "$work/truncated.json"
expect "not JSON" "notjson\.json: not valid JSON" check --vectors "$work/notjson.json"
expect "wrong format" "wrongformat\.json: not a quatref vector file" check --vectors "$work/wrongformat.json"
expect "format of the wrong type" "formattype\.json: malformed: .*type must be string" check --vectors "$work/formattype.json"
expect "format version 2" "version2\.json: unsupported format_version" check --vectors "$work/version2.json"
expect "no format version" "noversion\.json: unsupported format_version" check --vectors "$work/noversion.json"
expect "groups not an array" "groups\.json: .*groups.* is not an array" check --vectors "$work/groups.json"
expect "missing field" "noinput\.json.*$id.*input" check --vectors "$work/noinput.json"
expect "array too short" "shortarray\.json.*$id.*array of 4" check --vectors "$work/shortarray.json"
expect "decimal, not hex" "decimal\.json.*$id.*0\.5" check --vectors "$work/decimal.json"
expect "duplicate id" "duplicate\.json.*$id.*duplicate test id" check --vectors "$work/duplicate.json"
expect "missing path" "$work/nope: no such file or directory" check --vectors "$work/nope"
mkdir -p "$work/emptydir"
expect "empty folder" "emptydir: no vector files" check --vectors "$work/emptydir"
# A manifest that does not match: a folder copy of norm.json with its manifest line, then edited.
mkdir -p "$work/m"; cp "$src/vectors/norm.json" "$work/m/"
(cd "$work/m" && sha256sum norm.json > MANIFEST.sha256)
check --vectors "$work/m" >/dev/null 2>&1 || fail "a folder that matches its manifest is refused"
rm -f "$work/out.json"
echo " " >> "$work/m/norm.json"
expect "manifest mismatch" "m/norm\.json: does not match .*MANIFEST\.sha256" check --vectors "$work/m"
# Zero tests of the subject's convention: refused, never a vacuous pass.
expect "nothing checked" "onlyfloat\.json: no test of convention hamilton/active/scalar_first among [0-9]+ tests: nothing was checked" \
  check --vectors "$work/onlyfloat.json"

# ---- protocol subjects (crashes, hangs and garbage mid-run: tests/check_exec_test.py) ----
expect "no handshake" "did not greet" check_exec --exec "exit 0" --timeout 2
expect "bad handshake" "greeted with \"nonsense\"" check_exec --exec "echo nonsense; cat" --timeout 2
expect "silent subject" "did not greet: subject hung" check_exec --exec "sleep 30" --timeout 1
cat >"$work/fails_at_once.sh" <<'SH'
#!/bin/sh
read hello; echo "hello broken 1"
while read line; do echo "ok 0x1p+0 0x0p+0"; done
SH
chmod +x "$work/fails_at_once.sh"
# (Without --json here: a broken subject's report, when asked for, is written whole: it is the
# run's content, not a partial file.)
expect "wrong counts on every answer" "broke the protocol on [0-9]+ tests.*numbers" \
  "$quatref" check --exec "$work/fails_at_once.sh" --quiet --vectors "$src/vectors/norm.json"

# ---- the command line ----------------------------------------------------------------
expect "unknown option" "quatref check: unknown option --frobnicate" check --frobnicate
expect "unknown command" "quatref: unknown command 'frobnicate'" "$quatref" frobnicate
expect "conflicting options" "exactly one of --impl NAME" check --impl fast --exec "cat"
expect "audit: conflicting options" "exactly one of --lib NAME" "$quatref" audit --lib fast --all --out "$work/a"
expect "option without its value" "--vectors needs a value" check --vectors
expect "a number that is not one" "--count: 'many' is not a number" "$quatref" gen --level 2 --count many --out "$work/g"
expect "unwritable --json" "cannot create a temporary file for \"/nonexistent/dir/r\.json\"" \
  "$quatref" check --impl fast --quiet --json /nonexistent/dir/r.json
expect "unwritable gen --out" "cannot create directories.*/proc/quatref" "$quatref" gen --out /proc/quatref
expect "unwritable audit --out" "/proc/quatref: cannot create the folder" "$quatref" audit --lib fast --out /proc/quatref

[ $failures -eq 0 ] && echo "bad input: every case refused in one line with exit 2" || echo "$failures failures"
exit $((failures > 0))
