#!/usr/bin/env python3
"""The include graph runs one way: reference <- vectors <- properties <- tools,
and impl/ (quatref::fast) shares no code with reference/ (README, "Independence").

For every source file under a layer's folder, each #include is resolved the
way the compiler would find it in this tree: a quoted name next to the file
first, then every tracked file whose path ends with the name (namespaced
names like <quatref/vectors/check.hpp> resolve to one file; flat ones like
<subject.hpp> to every file of that name). An include is a violation when
every file it can resolve to lies in a layer the including layer must not
see. System headers resolve to nothing and pass.

Usage: include_direction_test.py [ROOT]        check the tree at ROOT
       include_direction_test.py --self-test   show that a violation fails
Exit 0 when clean, 1 naming each violation as FILE:LINE: INCLUDE -> TARGET.
"""
import os
import re
import subprocess
import sys
import tempfile

# Which top-level folders a layer may include from (itself always).
ALLOWED = {
    "reference": {"reference"},
    "impl": {"impl"},
    "vectors": {"reference", "vectors"},
    "properties": {"reference", "vectors", "properties", "impl"},
}
SOURCE = re.compile(r"\.(hpp|h|cpp|cc|ipp)$")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files"], check=True, capture_output=True, text=True).stdout
        files = out.split()
    except (subprocess.CalledProcessError, FileNotFoundError):
        files = []
    if not files:  # not a git tree (the self-test): walk it
        for d, _, names in os.walk(root):
            for n in names:
                files.append(os.path.relpath(os.path.join(d, n), root))
    return [f for f in files if SOURCE.search(f)]


def layer_of(path):
    return path.split("/", 1)[0]


def violations(root):
    files = tracked_files(root)
    by_suffix = {}
    for f in files:
        parts = f.split("/")
        for i in range(len(parts)):
            by_suffix.setdefault("/".join(parts[i:]), []).append(f)
    found = []
    for f in files:
        layer = layer_of(f)
        if layer not in ALLOWED:
            continue
        with open(os.path.join(root, f), encoding="utf-8", errors="replace") as fh:
            for n, line in enumerate(fh, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                quote, name = m.groups()
                targets = []
                if quote == '"':
                    local = os.path.normpath(os.path.join(os.path.dirname(f), name))
                    if local in files:
                        targets = [local]
                if not targets:
                    targets = by_suffix.get(os.path.normpath(name), [])
                if not targets:
                    continue  # a system or third-party header
                allowed = ALLOWED[layer] | {layer}
                if all(layer_of(t) not in allowed for t in targets):
                    found.append(f"{f}:{n}: #include {quote}{name}{'>' if quote == '<' else quote} -> "
                                 f"{', '.join(sorted(targets))} ({layer}/ must not include {layer_of(targets[0])}/)")
    return found


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        def write(path, text):
            os.makedirs(os.path.dirname(os.path.join(tmp, path)), exist_ok=True)
            with open(os.path.join(tmp, path), "w") as fh:
                fh.write(text)
        write("tools/subjects/fast_adapter.hpp", "#pragma once\n")
        write("tools/cli.hpp", "#pragma once\n")
        write("reference/include/quatref/reference/types.hpp", "#pragma once\n")
        write("vectors/include/quatref/vectors/check.hpp", '#include "cli.hpp"\n')             # vectors -> tools
        write("properties/src/ok.cpp", "#include <quatref/vectors/check.hpp>\n#include <vector>\n")
        write("properties/src/bad.cpp", "#include <fast_adapter.hpp>\n")                       # properties -> tools
        write("impl/src/bad.cpp", "#include <quatref/reference/types.hpp>\n")                  # impl -> reference
        got = violations(tmp)
        want = ["vectors/include/quatref/vectors/check.hpp:1", "properties/src/bad.cpp:1", "impl/src/bad.cpp:1"]
        missing = [w for w in want if not any(g.startswith(w + ":") for g in got)]
        extra = [g for g in got if not any(g.startswith(w + ":") for w in want)]
        if missing or extra:
            print("self-test FAILED: missed", missing, "wrongly flagged", extra)
            return 1
        print(f"self-test: the 3 planted violations are named, the 2 clean includes pass")
        return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    found = violations(root)
    for v in found:
        print(v)
    if found:
        print(f"{len(found)} include(s) against the layering (reference <- vectors <- properties <- tools; impl alone)")
        return 1
    print("include direction: clean (reference <- vectors <- properties <- tools; impl includes no reference/)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
