#!/usr/bin/env python3
"""A quatref subject (tools/PROTOCOL.md) for scipy.spatial.transform.Rotation.

    quatref check --exec '/usr/bin/python3 tools/adapters/scipy_adapter.py' \
                  --convention hamilton,active,scalar_last

It calls scipy as its users would and translates only the layout. scipy's
convention (documented): quaternions are scalar-last (x, y, z, w) in from_quat
and as_quat; as_matrix and apply are the active rotation; r1 * r2 is "r2 then
r1", whose quaternion is the Hamilton product r1 (.) r2. So the subject is
hamilton,active,scalar_last.

scipy normalises every quaternion on input (Rotation.from_quat) and raises
ValueError on a zero or NaN norm: that is the library's behaviour and is kept,
so for instance `product` of non-unit quaternions answers the product of the
normalised ones. Where scipy raises, the answer is "error"; results are never
corrected. Operations Rotation lacks are answered "unsupported".
"""
import sys
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, Slerp

warnings.simplefilter("ignore")  # numpy's RuntimeWarnings only print; results are untouched

# ---- operations (quaternions scalar-last, as on the wire and in scipy) -----------


def product(a, b):
    return (Rotation.from_quat(a) * Rotation.from_quat(b)).as_quat()


def normalize(a):
    return Rotation.from_quat(a).as_quat()


def inverse(a):
    return Rotation.from_quat(a).inv().as_quat()


def rotate(q, v):
    return Rotation.from_quat(q).apply(v)


def to_matrix(q):
    return Rotation.from_quat(q).as_matrix().ravel()  # row-major


def from_matrix(m):
    return Rotation.from_matrix(np.reshape(m, (3, 3))).as_quat()


def from_rotation_vector(r):
    return Rotation.from_rotvec(r).as_quat()


def to_rotation_vector(q):
    return Rotation.from_quat(q).as_rotvec()


def slerp(a, b, t):
    return Slerp([0.0, 1.0], Rotation.from_quat([a, b]))(t[0]).as_quat()


def angle_between(a, b):
    return [(Rotation.from_quat(a).inv() * Rotation.from_quat(b)).magnitude()]


# Rotation.align_vectors(a, b) returns the rotation C minimising sum |a_i - C b_i|^2
# (C takes frame b's vectors to a's), so align_vectors([b], [a]) takes a to b.
# With one pair the minimiser is not unique (scipy warns; any rotation taking the
# direction of a to that of b is one): scipy's choice is not necessarily the
# shortest arc.
def from_two_vectors(a, b):
    return Rotation.align_vectors([b], [a])[0].as_quat()


# Euler angles: scipy's as_euler/from_euler take the sequence as three letters,
# uppercase for intrinsic and lowercase for extrinsic rotations (its documentation:
# "{'X', 'Y', 'Z'} for intrinsic rotations, or {'x', 'y', 'z'} for extrinsic"),
# angles in the order of the letters, radians: all 24 of quatref's sequences
# (CONVENTIONS.md section 13) with the angles as given. Documented ranges: first
# and third angle in [-pi, pi], second in [-pi/2, pi/2] (Tait-Bryan) or [0, pi];
# at gimbal lock "the third angle is set to zero" (with a UserWarning, ignored).
def _seq(name):
    sense, axes = name.split("_")
    return axes.upper() if sense == "intrinsic" else axes
def _to_euler(seq):
    return lambda q: Rotation.from_quat(q).as_euler(seq)
def _from_euler(seq):
    return lambda a: Rotation.from_euler(seq, a).as_quat()
# Modified Rodrigues parameters (scipy >= 1.6): as_mrp "magnitude tan(theta / 4)",
# |p| <= 1 (the shorter rotation); from_mrp any p. scipy 1.10 has no Gibbs vector
# (to/from_rodrigues: unsupported), no shadow set and no rates.
def to_mrp(q):
    return Rotation.from_quat(q).as_mrp()
def from_mrp(p):
    return Rotation.from_mrp(p).as_quat()

# ---- the protocol ----------------------------------------------------------------

OPERATIONS = {  # name: (function, input kinds 'q' quaternion, 'v' vector, 'm' matrix, 's' scalar)
    "product": (product, "qq"), "normalize": (normalize, "q"), "inverse": (inverse, "q"),
    "rotate": (rotate, "qv"), "to_matrix": (to_matrix, "q"), "from_matrix": (from_matrix, "m"),
    "from_rotation_vector": (from_rotation_vector, "v"), "to_rotation_vector": (to_rotation_vector, "q"),
    "slerp": (slerp, "qqs"), "angle_between": (angle_between, "qq"),
    "to_mrp": (to_mrp, "q"), "from_mrp": (from_mrp, "v"),
    "from_two_vectors": (from_two_vectors, "vv"),
}
for _sense in ("intrinsic", "extrinsic"):
    for _axes in ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"):
        _name = _sense + "_" + _axes
        OPERATIONS["to_euler_" + _name] = (_to_euler(_seq(_name)), "q")
        OPERATIONS["from_euler_" + _name] = (_from_euler(_seq(_name)), "v")
SIZES = {"q": 4, "v": 3, "m": 9, "s": 1}


def answer(line):
    words = line.split()
    op, args = words[0], words[1:]
    if op not in OPERATIONS:
        return "unsupported"
    fn, kinds = OPERATIONS[op]
    try:
        nums = [float.fromhex(a) for a in args]
    except ValueError:
        return "error malformed request: a number is not a hex float"
    need = sum(SIZES[k] for k in kinds)
    if len(nums) != need:
        return "error malformed request: %s takes %d numbers, got %d" % (op, need, len(nums))
    inputs, k = [], 0
    for kind in kinds:
        inputs.append(np.array(nums[k:k + SIZES[kind]], dtype=np.float64))
        k += SIZES[kind]
    try:
        out = fn(*inputs)
    except Exception as e:  # scipy refuses: ValueError (zero/NaN norm, t outside [0, 1], ...)
        return "error %s: %s" % (type(e).__name__, " ".join(str(e).split()))
    return "ok " + " ".join(float.hex(float(x)) for x in np.ravel(out))


def main():
    for raw in sys.stdin:
        line = raw.strip()
        if line.startswith("quatref-protocol"):
            print("hello scipy scipy %s (numpy %s, Python %d.%d)" % ((scipy.__version__, np.__version__) + sys.version_info[:2]),
                  flush=True)
        elif line == "quit":
            return
        elif line:
            print(answer(line), flush=True)


if __name__ == "__main__":
    main()
