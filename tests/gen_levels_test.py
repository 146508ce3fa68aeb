#!/usr/bin/python3
"""quatref gen, level 2: shards partition the cases (their ids are disjoint and
together are exactly the unsharded run's), the same seed gives byte-identical
files, another seed other tests, and level 2 refuses to write without --out.
Usage: gen_levels_test.py <quatref binary> <scratch dir>"""
import json
import os
import shutil
import subprocess
import sys

quatref, scratch = sys.argv[1:3]
shutil.rmtree(scratch, ignore_errors=True)
passed = failed = 0


def check(cond, what):
    global passed, failed
    passed, failed = (passed + 1, failed) if cond else (passed, failed + 1)
    if not cond:
        print("FAIL:", what)


def gen(out, *args):
    p = subprocess.run([quatref, "gen", "--level", "2", "--count", "12", "--family", "product", "--family", "from_matrix",
                        "--out", out, *args], capture_output=True, text=True, timeout=600)
    check(p.returncode == 0, f"gen {args} exit {p.returncode}: {p.stderr}")


def ids(folder):
    out = set()
    for name in sorted(os.listdir(folder)):
        doc = json.load(open(os.path.join(folder, name)))
        for g in doc["groups"]:
            out |= {(name, g["operation"], json.dumps(g["convention"], sort_keys=True), t["id"]) for t in g["tests"]}
    return out


gen(f"{scratch}/full")
gen(f"{scratch}/again")
for i in range(3):
    gen(f"{scratch}/s{i}", "--shard", f"{i}/3")
gen(f"{scratch}/other", "--seed", "12345")
full = ids(f"{scratch}/full")
shards = [ids(f"{scratch}/s{i}") for i in range(3)]
check(len(full) > 100, f"level 2 wrote tests ({len(full)})")
check(set().union(*shards) == full, "the shards together are the full run")
check(sum(len(s) for s in shards) == len(full), "the shards are disjoint")
for name in os.listdir(f"{scratch}/full"):
    check(open(f"{scratch}/full/{name}", "rb").read() == open(f"{scratch}/again/{name}", "rb").read(),
          f"{name}: same seed, byte-identical")
other = ids(f"{scratch}/other")
check(len(other & full) < len(full) // 2, "another seed draws other random cases")
doc = json.load(open(f"{scratch}/s1/product.json"))
check(doc["provenance"]["shard"] == "1/3" and doc["provenance"]["level"] == 2, "the provenance records level and shard")
p = subprocess.run([quatref, "gen", "--level", "2"], capture_output=True, text=True)
check(p.returncode == 2 and "--out" in p.stderr, "level 2 without --out is a usage error")
p = subprocess.run([quatref, "gen", "--shard", "3/3", "--out", scratch], capture_output=True, text=True)
check(p.returncode == 2, "a shard index out of range is a usage error")
check(not any(".partial." in f for d in os.listdir(scratch) for f in os.listdir(os.path.join(scratch, d))),
      "no partial files are left behind")
shutil.rmtree(scratch, ignore_errors=True)
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
