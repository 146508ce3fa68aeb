#!/usr/bin/env python3
"""The operation table (vectors/include/quatref/vectors/operation_table.hpp) is
the one list of operations; the places that must name every operation are
checked against it (issue 18):

- `quatref check --list-operations`-free: the table itself is read here from
  the header (one X(...) row per operation), and
- vectors/README.md's operations table names every operation, and its budget
  table has a row (anchor) per budget anchor with the table's budget value;
- vectors/schema.json's enum of operation names is the table's (the Euler
  names are a pattern there);
- tools/PROTOCOL.md refers to the operations by the README's table (checked:
  the link is there);
- every operation a protocol adapter of tools/adapters/ (Python dicts,
  JavaScript handler tables) maps is an operation of the table, or one of the
  72 Euler operations.

Usage: operation_table_test.py SOURCE_DIR; exit 1 naming each mismatch.
"""
import glob
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
problems = []

table = open(os.path.join(root, "vectors/include/quatref/vectors/operation_table.hpp")).read()
rows = re.findall(r'^\s*X\((\w+), "(\w+)", \(([^)]*)\), \(([^)]*)\), \((.*?)\), (\w+), (\w+), (\w+), ([0-9.]+), "([\w-]+)", "([^"]*)"\)',
                  table, re.M)
ops = {r[0]: {"family": r[1], "budget": float(r[8]), "anchor": r[9], "metric": r[5]} for r in rows}
if len(ops) < 31:
    problems.append(f"operation_table.hpp: read {len(ops)} rows, expected at least 31 (the parser no longer matches?)")
euler = {"from_euler": 40.0, "to_euler": 80.0, "matrix_to_euler": 96.0}
sequences = [s + a for s in ("intrinsic_", "extrinsic_")
             for a in ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")]
all_names = set(ops) | {f"{p}_{s}" for p in euler for s in sequences}

readme = open(os.path.join(root, "vectors/README.md")).read()
ops_section = readme[readme.index("## Operations, conventions"):readme.index("## Metrics")]
for name in ops:
    if not re.search(r"`" + re.escape(name) + r"`", ops_section):
        problems.append(f"vectors/README.md, Operations: no row names `{name}`")
budget_rows = dict(re.findall(r'^\| <a id="([\w-]+)"></a>[^|]*\| `?([0-9.]+)', readme, re.M))
for name, o in list(ops.items()) + [(k, {"anchor": k, "budget": v}) for k, v in euler.items()]:
    a = o["anchor"]
    if a not in budget_rows:
        problems.append(f"vectors/README.md, Budgets: no row with anchor {a} (operation {name})")
    elif float(budget_rows[a]) != o["budget"]:
        problems.append(f"vectors/README.md, Budgets: {a} says {budget_rows[a]}, the table {o['budget']:g} (operation {name})")
for a in budget_rows:
    if a not in {o["anchor"] for o in ops.values()} | set(euler):
        problems.append(f"vectors/README.md, Budgets: anchor {a} names no operation of the table")

# The JSON Schema of a vector file names the operations too.
import json
schema = json.load(open(os.path.join(root, "vectors/schema.json")))
def enums(node):
    if isinstance(node, dict):
        if "enum" in node and "add" in node["enum"]:
            yield set(node["enum"])
        for v in node.values():
            yield from enums(v)
    elif isinstance(node, list):
        for v in node:
            yield from enums(v)
found = list(enums(schema))
if not found:
    problems.append("vectors/schema.json: no enum of operation names found")
for e in found:
    for name in sorted(set(ops) - e):
        problems.append(f"vectors/schema.json: the operation enum lacks '{name}'")
    for name in sorted(e - set(ops)):
        problems.append(f"vectors/schema.json: the operation enum names '{name}', which is no row of the table")

protocol = open(os.path.join(root, "tools/PROTOCOL.md")).read()
if "vectors/README.md" not in protocol:
    problems.append("tools/PROTOCOL.md: no reference to the operations table of vectors/README.md")

mapped = 0
for path in sorted(glob.glob(os.path.join(root, "tools/adapters/*.py")) + glob.glob(os.path.join(root, "tools/adapters/js/*.mjs"))):
    text = open(path).read()
    # Python: "name": (fn, "kinds"); JavaScript: name: (...) => or 'name': in a handler object.
    names = set(re.findall(r'"(\w+)": \(\w+, "[qvms]*"\)', text)) | set(re.findall(r"^\s+'?(\w+)'?: \(", text, re.M))
    for n in names:
        mapped += 1
        if n not in all_names and not n.startswith(("from_euler_", "to_euler_", "matrix_to_euler_")):
            problems.append(f"{os.path.relpath(path, root)}: maps '{n}', which is no operation of the table")

for p in problems:
    print(p)
if problems:
    print(f"{len(problems)} mismatch(es) with the operation table")
    sys.exit(1)
print(f"operation table: {len(ops)} rows + 72 Euler operations; README operations and budgets agree "
      f"({len(budget_rows)} budget rows), {mapped} adapter mappings name table operations")
