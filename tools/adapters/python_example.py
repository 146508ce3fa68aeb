#!/usr/bin/env python3
"""A complete quatref subject in plain Python (standard library only).

It speaks the text protocol of tools/PROTOCOL.md on stdin/stdout and
implements a handful of operations carefully enough to pass the golden
vectors on all of them:

    quatref check --exec 'python3 tools/adapters/python_example.py'

With --scalar-last it exchanges quaternions as (x, y, z, w), to show the
storage convention at work:

    quatref check --exec 'python3 tools/adapters/python_example.py --scalar-last' \
                  --convention hamilton,active,scalar_last

Operations it does not implement are answered with "unsupported".
"""
import math
import sys

SCALAR_LAST = "--scalar-last" in sys.argv[1:]


class Refused(Exception):
    """The input is outside the operation's domain: answered with 'error'."""


def finite(*xs):
    if not all(math.isfinite(x) for x in xs):
        raise Refused("NaN or infinite input")


def scaled(q):
    """q / 2^k with 2^k ~ max |q_i| (exact), and k: squares cannot overflow or underflow."""
    m = max(abs(x) for x in q)
    if m == 0:
        raise Refused("zero quaternion")
    k = math.frexp(m)[1]
    return [math.ldexp(x, -k) for x in q], k


# ---- operations (quaternions scalar-first internally) -----------------------

def add(a, b):
    return [x + y for x, y in zip(a, b)]


def subtract(a, b):
    return [x - y for x, y in zip(a, b)]


def conjugate(a):
    return [a[0], -a[1], -a[2], -a[3]]


def product(a, b):
    """Hamilton product, eq. 5."""
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return [a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0]


def norm(a):
    return [math.hypot(*a)]  # scaled internally: no overflow or underflow


def normalize(a):
    finite(*a)
    s, _ = scaled(a)
    n = math.sqrt(sum(x * x for x in s))
    return [x / n for x in s]


def to_matrix(q):
    """Active matrix R(q / |q|), row-major (CONVENTIONS.md section 3)."""
    finite(*q)
    s, _ = scaled(q)
    w, x, y, z = s
    n2 = w * w + x * x + y * y + z * z
    return [(w * w + x * x - y * y - z * z) / n2, 2 * (x * y - w * z) / n2, 2 * (x * z + w * y) / n2,
            2 * (x * y + w * z) / n2, (w * w - x * x + y * y - z * z) / n2, 2 * (y * z - w * x) / n2,
            2 * (x * z - w * y) / n2, 2 * (y * z + w * x) / n2, (w * w - x * x - y * y + z * z) / n2]


def rotate(q, v):
    """R(q) v, with R built from the scaled quaternion."""
    finite(*v)
    m = to_matrix(q)
    return [m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2] for i in range(3)]


def from_matrix(m):
    """Shepperd's method with the largest pivot on the active matrix R (no projection)."""
    finite(*m)
    r = [m[0:3], m[3:6], m[6:9]]
    det = (r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
           + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]))
    if det < 0:
        raise Refused("reflection (det < 0)")
    if det == 0:
        raise Refused("singular matrix")
    tr = r[0][0] + r[1][1] + r[2][2]
    d = [1 + tr, 1 - tr + 2 * r[0][0], 1 - tr + 2 * r[1][1], 1 - tr + 2 * r[2][2]]
    p = max(range(4), key=lambda i: (d[i], -i))
    qp = math.sqrt(d[p]) / 2
    f = 4 * qp
    # Active R = A^T: 4 q0 qi come from R[k][j] - R[j][k], the pair products from sums.
    if p == 0:
        q = [qp, (r[2][1] - r[1][2]) / f, (r[0][2] - r[2][0]) / f, (r[1][0] - r[0][1]) / f]
    elif p == 1:
        q = [(r[2][1] - r[1][2]) / f, qp, (r[0][1] + r[1][0]) / f, (r[0][2] + r[2][0]) / f]
    elif p == 2:
        q = [(r[0][2] - r[2][0]) / f, (r[0][1] + r[1][0]) / f, qp, (r[1][2] + r[2][1]) / f]
    else:
        q = [(r[1][0] - r[0][1]) / f, (r[0][2] + r[2][0]) / f, (r[1][2] + r[2][1]) / f, qp]
    q = normalize(q)
    # canonical sign: w > 0, or the first non-zero component positive
    for x in q:
        if x != 0:
            return q if x > 0 else [-y for y in q]
    return q


# ---- the protocol ----------------------------------------------------------------

OPERATIONS = {  # name: (function, input sizes, input kinds 'q' quaternion / 'v' other)
    "add": (add, "qq"), "subtract": (subtract, "qq"), "conjugate": (conjugate, "q"),
    "product": (product, "qq"), "norm": (norm, "q"), "normalize": (normalize, "q"),
    "rotate": (rotate, "qv"), "to_matrix": (to_matrix, "q"), "from_matrix": (from_matrix, "m"),
}
SIZES = {"q": 4, "v": 3, "m": 9}
OUTPUT_IS_QUAT = {"add", "subtract", "conjugate", "product", "normalize", "from_matrix"}


def from_wire(q):
    return [q[3], q[0], q[1], q[2]] if SCALAR_LAST else q


def to_wire(q):
    return [q[1], q[2], q[3], q[0]] if SCALAR_LAST else q


def answer(line):
    words = line.split()
    op, args = words[0], words[1:]
    if op not in OPERATIONS:
        return "unsupported"
    fn, kinds = OPERATIONS[op]
    nums = [float.fromhex(a) for a in args]
    inputs, k = [], 0
    for kind in kinds:
        v = nums[k:k + SIZES[kind]]
        k += SIZES[kind]
        inputs.append(from_wire(v) if kind == "q" else v)
    try:
        out = fn(*inputs)
    except Refused as e:
        return "error " + str(e)
    except (ValueError, ZeroDivisionError, OverflowError) as e:
        return "error " + type(e).__name__
    if op in OUTPUT_IS_QUAT:
        out = to_wire(out)
    return "ok " + " ".join(float.hex(x) for x in out)


def main():
    for raw in sys.stdin:
        line = raw.strip()
        if line.startswith("quatref-protocol"):
            print("hello python-example 1.0 (Python %d.%d)" % sys.version_info[:2], flush=True)
        elif line == "quit":
            return
        elif line:
            print(answer(line), flush=True)


if __name__ == "__main__":
    main()
