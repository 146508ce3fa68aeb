#!/usr/bin/env python3
"""A protocol subject (tools/PROTOCOL.md) in any of the eight conventions, for
the checker's convention tests (tests/convention_derivation_test.sh).

    convention_subject.py PRODUCT SENSE STORAGE [--break product|matrix] [--greet] [--assume-unit]

PRODUCT hamilton|shuster, SENSE active|passive, STORAGE scalar_first|scalar_last.
Each convention's operations are written from their own formulas, not by
transforming another convention's answers (so that the checker's exact
rewrites of the canonical tests are tested against an independent reading):

- product: eq. 5 (Hamilton) or eq. 6 (Shuster) as printed, term by term;
- error_quaternion: eq. 23 with the convention's own product, q * qd^-1
  (CONVENTIONS.md section 8);
- to_matrix: the active matrix R(q) (section 3) or the attitude matrix
  A(q) of eqs. 19-20, entry by entry; rotate: that matrix times v;
- from_matrix: Shepperd's method (eqs. 21-22) on R or on A, each with its own
  index pairs.

--break product answers the other product (a Hamilton product declared
Shuster, or the reverse); --break matrix answers the other sense's matrix
(transposed) in to_matrix, rotate and from_matrix. --greet declares the
convention in the greeting (convention=PRODUCT,SENSE,STORAGE). --assume-unit
computes the active matrix without dividing by |q|^2 (right only for unit
quaternions; with --greet the greeting declares contract=unit:4). Every other operation of
python_example.py (add, conjugate, norm, normalize, ...) is answered by it.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "adapters"))
import python_example as ex  # noqa: E402  (its careful scaling and protocol helpers)

PRODUCT, SENSE, STORAGE = sys.argv[1:4]
BREAK = sys.argv[sys.argv.index("--break") + 1] if "--break" in sys.argv else ""
assert PRODUCT in ("hamilton", "shuster") and SENSE in ("active", "passive")
assert STORAGE in ("scalar_first", "scalar_last")


def hamilton(a, b):
    """Eq. 5: [a0 b0 - va.vb, a0 vb + b0 va + va x vb]."""
    return ex.product(a, b)


def shuster(a, b):
    """Eq. 6: [a0 b0 - va.vb, a0 vb + b0 va - va x vb]."""
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return [a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + b0 * a1 - (a2 * b3 - a3 * b2),
            a0 * b2 + b0 * a2 - (a3 * b1 - a1 * b3),
            a0 * b3 + b0 * a3 - (a1 * b2 - a2 * b1)]


def own_product():
    shus = PRODUCT == "shuster"
    if BREAK == "product":
        shus = not shus
    return shuster if shus else hamilton


def product(a, b):
    return own_product()(a, b)


def inverse(q):
    """conj(q) / |q|^2, from the scaled quaternion (no overflow)."""
    ex.finite(*q)
    s, k = ex.scaled(q)
    n2 = sum(x * x for x in s)
    return [math.ldexp(c / n2, -k) for c in ex.conjugate(s)]


def error_quaternion(q, qd):
    """Eq. 23 with this convention's product: q * qd^-1."""
    ex.finite(*q)
    return own_product()(q, inverse(qd))


ASSUME_UNIT = "--assume-unit" in sys.argv[4:]


def active_matrix(q):
    """R(q); with --assume-unit, without the division by |q|^2 (right for unit q only)."""
    if not ASSUME_UNIT:
        return ex.to_matrix(q)
    ex.finite(*q)
    w, x, y, z = q
    return [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]


def attitude_matrix(q):
    """A(q) of eqs. 19-20, (q0^2 - |v|^2) I + 2 v v^T - 2 q0 [v x], over |q|^2."""
    ex.finite(*q)
    s, _ = ex.scaled(q)
    w, x, y, z = s
    n2 = w * w + x * x + y * y + z * z
    return [(w * w + x * x - y * y - z * z) / n2, 2 * (x * y + w * z) / n2, 2 * (x * z - w * y) / n2,
            2 * (x * y - w * z) / n2, (w * w - x * x + y * y - z * z) / n2, 2 * (y * z + w * x) / n2,
            2 * (x * z + w * y) / n2, 2 * (y * z - w * x) / n2, (w * w - x * x - y * y + z * z) / n2]


def passive_answers():
    return (SENSE == "passive") != (BREAK == "matrix")


def to_matrix(q):
    return attitude_matrix(q) if passive_answers() else active_matrix(q)


def rotate(q, v):
    ex.finite(*v)
    m = to_matrix(q)
    return [m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2] for i in range(3)]


def from_attitude_matrix(m):
    """Shepperd on A (eqs. 21-22 as derived for A): 4 q0 q1 = A23 - A32, ..."""
    ex.finite(*m)
    a = [m[0:3], m[3:6], m[6:9]]
    det = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
           + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
    if det < 0:
        raise ex.Refused("reflection (det < 0)")
    if det == 0:
        raise ex.Refused("singular matrix")
    tr = a[0][0] + a[1][1] + a[2][2]
    d = [1 + tr, 1 - tr + 2 * a[0][0], 1 - tr + 2 * a[1][1], 1 - tr + 2 * a[2][2]]
    p = max(range(4), key=lambda i: (d[i], -i))
    qp = math.sqrt(d[p]) / 2
    f = 4 * qp
    if p == 0:
        q = [qp, (a[1][2] - a[2][1]) / f, (a[2][0] - a[0][2]) / f, (a[0][1] - a[1][0]) / f]
    elif p == 1:
        q = [(a[1][2] - a[2][1]) / f, qp, (a[0][1] + a[1][0]) / f, (a[0][2] + a[2][0]) / f]
    elif p == 2:
        q = [(a[2][0] - a[0][2]) / f, (a[0][1] + a[1][0]) / f, qp, (a[1][2] + a[2][1]) / f]
    else:
        q = [(a[0][1] - a[1][0]) / f, (a[0][2] + a[2][0]) / f, (a[1][2] + a[2][1]) / f, qp]
    return ex.normalize(q)


def from_matrix(m):
    return from_attitude_matrix(m) if passive_answers() else ex.from_matrix(m)


ex.OPERATIONS.update({
    "product": (product, "qq"), "error_quaternion": (error_quaternion, "qq"),
    "rotate": (rotate, "qv"), "to_matrix": (to_matrix, "q"), "from_matrix": (from_matrix, "m"),
})
ex.OUTPUT_IS_QUAT.add("error_quaternion")
ex.SCALAR_LAST = STORAGE == "scalar_last"

GREET = "--greet" in sys.argv[4:]


def main():
    """python_example's loop; with --greet the greeting declares the convention."""
    for raw in sys.stdin:
        line = raw.strip()
        if line.startswith("quatref-protocol"):
            word = f" convention={PRODUCT},{SENSE},{STORAGE}" if GREET else ""
            if ASSUME_UNIT and GREET:
                word += " contract=unit:4"
            print(f"hello convention-subject 1.0{word}", flush=True)
        elif line == "quit":
            return
        elif line:
            print(ex.answer(line), flush=True)


if __name__ == "__main__":
    main()
