#!/usr/bin/env python3
"""A subject that misbehaves once each way, for tests/check_exec_test.py: the
first 'norm' request kills the process, the first 'normalize' hangs, the first
'conjugate' answers garbage, the first 'add' answers the wrong number of
values. Every later request is answered correctly (norm, normalize,
conjugate, add) or 'unsupported'. State survives restarts in the file named
by argv[1]."""
import math
import os
import sys
import time

state_file = sys.argv[1]
done = set(open(state_file).read().split()) if os.path.exists(state_file) else set()


def once(what):
    if what in done:
        return False
    done.add(what)
    with open(state_file, "w") as f:
        f.write(" ".join(sorted(done)))
    return True


for raw in sys.stdin:
    words = raw.split()
    if not words:
        continue
    if words[0] == "quatref-protocol":
        print("hello misbehaving 0", flush=True)
        continue
    if words[0] == "quit":
        break
    op, nums = words[0], [float.fromhex(w) for w in words[1:]]
    if op == "norm":
        if once("crash"):
            os._exit(3)
        print("ok " + math.hypot(*nums).hex(), flush=True)
    elif op == "normalize":
        if once("hang"):
            time.sleep(3600)
        m = max(abs(x) for x in nums)
        if m == 0 or not all(math.isfinite(x) for x in nums):
            print("error zero or non-finite", flush=True)
            continue
        k = math.frexp(m)[1]
        s = [math.ldexp(x, -k) for x in nums]
        n = math.sqrt(sum(x * x for x in s))
        print("ok " + " ".join((x / n).hex() for x in s), flush=True)
    elif op == "conjugate":
        if once("garbage"):
            print("ok 0x1p+0 banana 0x0p+0 0x0p+0", flush=True)
            continue
        print("ok " + " ".join(x.hex() for x in [nums[0], -nums[1], -nums[2], -nums[3]]), flush=True)
    elif op == "add":
        if once("short"):
            print("ok 0x1p+0", flush=True)
            continue
        print("ok " + " ".join((a + b).hex() for a, b in zip(nums[:4], nums[4:])), flush=True)
    else:
        print("unsupported", flush=True)
