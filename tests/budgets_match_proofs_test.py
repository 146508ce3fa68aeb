#!/usr/bin/python3
"""The budgets written in the committed vectors are the ones the Gappa proofs
claim (vectors/proofs/*.g '## check:' limits): a budget and its proof cannot
drift apart. Usage: budgets_match_proofs_test.py <source dir>"""
import json
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
claims = {}
for g in (root / "vectors" / "proofs").glob("*.g"):
    for m in re.finditer(r"^## check: (.*) <= (\S+)$", g.read_text(), re.M):
        claims.setdefault(g.stem, []).append(float(eval(m.group(2).replace("^", "**"))))
budgets = {}
for f in (root / "vectors").glob("*.json"):
    if f.name == "schema.json":
        continue
    for grp in json.loads(f.read_text())["groups"]:
        budgets.setdefault(grp["operation"], set()).add(grp["budget"])
expect = {"product": max(claims["product_w"] + claims["product_vec"]),
          "to_matrix": max(c for k, v in claims.items() if k.startswith("to_matrix") for c in v),
          "rotate": max(claims["rotate"])}
ok = 0
for op, limit in expect.items():
    if budgets.get(op) == {limit}:
        ok += 1
    else:
        print(f"FAIL: {op}: vectors say {budgets.get(op)}, the proofs claim {limit}")
print(f"{ok} passed, {len(expect) - ok} failed")
sys.exit(0 if ok == len(expect) else 1)
