#!/usr/bin/python3
"""Every committed vector file validates against vectors/schema.json (with the
Debian python3-jsonschema validator, independent of our C++ reader), and a
file with a broken field does not. Usage: vectors_schema_test.py <source dir>"""
import copy
import json
import pathlib
import sys

import jsonschema

root = pathlib.Path(sys.argv[1])
schema = json.loads((root / "vectors" / "schema.json").read_text())
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)

files = sorted(p for p in (root / "vectors").glob("*.json") if p.name != "schema.json")
assert files, "no vector files"
tests = 0
for path in files:
    doc = json.loads(path.read_text())
    errors = list(validator.iter_errors(doc))
    if errors:
        print(f"{path.name}: {errors[0].message} at {list(errors[0].absolute_path)}")
        sys.exit(1)
    tests += sum(len(g["tests"]) for g in doc["groups"])
    assert doc["number_of_tests"] == sum(len(g["tests"]) for g in doc["groups"]), path.name

# The schema can fail: a test with an unknown result, and one with a decimal input.
doc = json.loads(files[0].read_text())
broken = copy.deepcopy(doc)
broken["groups"][0]["tests"][0]["result"] = "maybe"
assert list(validator.iter_errors(broken)), "schema accepted result 'maybe'"
broken = copy.deepcopy(doc)
first_input = next(iter(broken["groups"][0]["tests"][0]["input"].values()))
first_input[0] = "1.5"
assert list(validator.iter_errors(broken)), "schema accepted a decimal input"
print(f"{len(files)} files, {tests} tests valid against vectors/schema.json")
print("2 passed, 0 failed")
