#!/usr/bin/python3
"""quatref check --exec: the Python example adapter passes every operation it
implements (both storage orders), a subject of the wrong storage convention
fails, and a subject that crashes, hangs and answers garbage is reported for
exactly the test that triggered each, restarted, and checked to the end.
Usage: check_exec_test.py <quatref binary> <source dir> <scratch dir>"""
import json
import os
import subprocess
import sys
import time

quatref, src, scratch = sys.argv[1:4]
os.makedirs(scratch, exist_ok=True)
example = f"/usr/bin/python3 {src}/tools/adapters/python_example.py"
passed = failed = 0


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAIL:", what)


def run(*args):
    out = os.path.join(scratch, "report.json")
    p = subprocess.run([quatref, "check", *args, "--json", out, "--quiet"], capture_output=True, text=True, timeout=600)
    report = json.load(open(out)) if os.path.exists(out) and p.returncode in (0, 1, 2) else None
    if os.path.exists(out):
        os.remove(out)
    return p, report


p, r = run("--exec", example)
check(p.returncode == 0, f"example adapter passes (exit {p.returncode}: {p.stderr})")
check(r and r["tests_run"] > 2000 and r["tests_failed"] == 0, "example adapter ran >2000 tests, none failed")
ops = {c["operation"].split()[0] for c in r["cells"] if c["flag"] == "*" and c["run"] > 0} if r else set()
check({"add", "product", "norm", "normalize", "rotate", "to_matrix", "from_matrix"} <= ops, f"operations run: {ops}")

p, r = run("--exec", example + " --scalar-last", "--convention", "hamilton,active,scalar_last")
check(p.returncode == 0 and r and r["tests_run"] > 500, "scalar-last mode passes its own groups")
p, r = run("--exec", example, "--convention", "scalar_last")
check(p.returncode == 2 and r is None and p.stderr.count("\n") == 1
      and "storage: the answers look scalar_first; declared scalar_last" in p.stderr,
      f"a scalar-first subject declared scalar-last is named by the probe in one line, exit 2 (exit {p.returncode}: {p.stderr})")
p, r = run("--no-probe", "--exec", example, "--convention", "scalar_last")
check(p.returncode == 1, "... and with --no-probe fails its tests")

state = os.path.join(scratch, "misbehave.state")
if os.path.exists(state):
    os.remove(state)
cmd = f"/usr/bin/python3 {src}/tests/support/misbehaving_subject.py {state}"
t0 = time.time()
p, r = run("--exec", cmd, "--timeout", "1", "--vectors", f"{src}/vectors/norm.json")
p2, r2 = run("--exec", cmd, "--timeout", "1", "--vectors", f"{src}/vectors/algebra.json")
elapsed = time.time() - t0
check(p.returncode == 2 and p2.returncode == 2, f"misbehaving subject: exit 2 ({p.returncode}, {p2.returncode})")
check("broke the protocol on 2 tests" in p.stderr and "norm.json test " in p.stderr,
      f"a one-line message names the count and the first test: {p.stderr}")
fails = (r["failures"] if r else []) + (r2["failures"] if r2 else [])
whats = [f["what"] for f in fails]
check(sum("crashed" in w for w in whats) == 1, f"one crash reported: {whats}")
check(sum("hung" in w for w in whats) == 1, f"one hang reported: {whats}")
check(sum("garbage" in w for w in whats) == 2, f"two garbage answers reported: {whats}")
check(len(fails) == 4, f"exactly the four triggering tests failed: {len(fails)}")
check(all(f["id"] and f["input"] for f in fails), "each failure names its test and inputs")
norm_cell = [c for c in r["cells"] if c["operation"].startswith("norm ") and c["flag"] == "*"][0] if r else None
check(norm_cell and norm_cell["passed"] == norm_cell["run"] - 1, "the check went on after the crash")
check(elapsed < 60, f"a hang costs one timeout, not the run ({elapsed:.1f} s)")

p, _ = run("--exec", "/bin/false")
check(p.returncode == 2 and "did not greet" in p.stderr, f"a subject that exits at once is a start error: {p.stderr}")
p, _ = run("--exec", "echo nonsense; cat")
check(p.returncode == 2 and "greeted with" in p.stderr, f"a bad handshake is a start error: {p.stderr}")

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
