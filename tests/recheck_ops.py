"""The mathematics behind tests/recheck_vectors.py.

Written from vectors/README.md and reference/CONVENTIONS.md only; it shares no code and, where
it can, no formula with the quatref generator.  Each operation returns the exact answer as a
list of components of three kinds:

  mpq   an exact rational (every polynomial/rational operation is computed this way),
  Surd  a + b sqrt(x) with rational a, b, x (norms, unit axes, ...): exact sign tests,
  mpf   an mpmath value at the current mp.prec (transcendental results); the driver
        evaluates twice at different precisions and uses only stable digits.

Whether a component is exactly zero is never read off an mpf: every exact zero is proved
here from the rational inputs (structure, or Lindemann-Weierstrass for trigonometric
polynomials) and returned as mpq(0).  A component that is zero but cannot be proved so
stays an mpf and the driver reports it as undecided instead of guessing.
"""

from fractions import Fraction

from gmpy2 import mpq, isqrt
import mpmath
from mpmath import mp, mpf

Q0, Q1, HALF = mpq(0), mpq(1), mpq(1, 2)
MPQ = type(Q0)


def sgn(x):
    return (x > 0) - (x < 0)


class Surd:
    """a + b*sqrt(x), exact; only combined with rationals or with Surds of the same x."""
    __slots__ = ('a', 'b', 'x')

    def __init__(self, a, b, x):
        self.a, self.b, self.x = mpq(a), mpq(b), mpq(x)

    def _ab(self, o):
        if isinstance(o, Surd):
            assert o.x == self.x or o.b == 0 or self.b == 0
            return o.a, o.b
        return mpq(o), Q0

    def __add__(self, o):
        a, b = self._ab(o)
        return Surd(self.a + a, self.b + b, self.x if self.b else (o.x if isinstance(o, Surd) else self.x))
    __radd__ = __add__

    def __neg__(self):
        return Surd(-self.a, -self.b, self.x)

    def __sub__(self, o):
        return self + (-o)

    def __rsub__(self, o):
        return (-self) + o

    def __mul__(self, r):  # by a rational only
        return Surd(self.a * r, self.b * r, self.x)
    __rmul__ = __mul__

    def sign(self):
        a, b, x = self.a, self.b, self.x
        if b == 0 or x == 0:
            return sgn(a)
        if a == 0 or sgn(a) == sgn(b):
            return sgn(b) if a == 0 else sgn(a)
        d = a * a - b * b * x
        return sgn(a) if d > 0 else (sgn(b) if d < 0 else 0)

    def value(self):
        return mf(self.a) + mf(self.b) * mpmath.sqrt(mf(self.x))

    def bounds(self, bits):
        """Rigorous rational bounds from an integer square root."""
        n, d = int(self.x.numerator), int(self.x.denominator)
        k = max(0, bits + 4 - (n * d).bit_length() // 2)
        r = isqrt((n * d) << (2 * k))
        lo, hi = mpq(r, d << k), mpq(r + 1, d << k) if r * r != (n * d) << (2 * k) else mpq(r, d << k)
        ends = (self.a + self.b * lo, self.a + self.b * hi)
        return min(ends), max(ends)


def surd(a, b, x):
    """a + b sqrt(x), as an exact rational when x is a rational square (so that every Surd
    left is irrational, hence never exactly on a rounding boundary)."""
    x = mpq(x)
    if b == 0 or x == 0:
        return mpq(a)
    n, d = isqrt(x.numerator), isqrt(x.denominator)
    if n * n == x.numerator and d * d == x.denominator:
        return mpq(a) + mpq(b) * mpq(n, d)
    return Surd(a, b, x)


def rsqrt(x, s=1):
    """s * sqrt(x) for a rational x >= 0, exactly (a rational when x is a square)."""
    return surd(0, s, x)


def esign(v):
    """Exact sign of an mpq or Surd; None for an mpf."""
    if isinstance(v, MPQ):
        return sgn(v)
    if isinstance(v, Surd):
        return v.sign()
    return None


def mf(v):
    """Any component as an mpf at the current precision."""
    if isinstance(v, MPQ):
        return mpf(int(v.numerator)) / int(v.denominator)
    if isinstance(v, Surd):
        return v.value()
    return v


# ---------------------------------------------------------------- quaternion algebra (exact)

def hmul(a, b):
    """Hamilton product (i^2 = j^2 = k^2 = ijk = -1), scalar first."""
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return (a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0)


def conj(a):
    return (a[0], -a[1], -a[2], -a[3])


def n2(a):
    return sum(x * x for x in a)


def scal(s, a):
    return tuple(s * x for x in a)


def qpow(d, m):
    """d^m for an integer m, up to a positive factor (d^-1 is conj(d) / |d|^2)."""
    base, r = (d if m >= 0 else conj(d)), (Q1, Q0, Q0, Q0)
    for _ in range(abs(m)):
        r = hmul(r, base)
    return r


def rot_numerators(q):
    """|q|^2 R(q), R(q) the active matrix: column c is vec(q [0, e_c] q*)."""
    cols = []
    for c in range(3):
        e = [Q0, Q0, Q0, Q0]
        e[c + 1] = Q1
        cols.append(hmul(hmul(q, e), conj(q))[1:])
    return [[cols[c][r] for c in range(3)] for r in range(3)]


def det3(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def canon_sign(comps):
    """Sign making the first non-zero component positive (exact signs only), or None."""
    for v in comps:
        s = esign(v)
        if s is None:
            return None
        if s:
            return s
    return 0


class Invalid(Exception):
    """The input breaks a documented rule; args[0] names the kind (CONVENTIONS.md s. 12)."""


# ---------------------------------------------------------------- nearest rotation

def nearest_rotation(m):
    """The rotation nearest to M (Frobenius).  Entries exact (mpq, or Surds sharing one
    sqrt) when M's structure allows it, else mpf from an SVD at the current precision.
    Exact cases: M^T M = c I (then R = M / sqrt c), and a 'cross' (row n and column k of M
    zero but for M[n][k]), where R splits into sign(M[n][k]) and the nearest orthogonal
    2 x 2 block, whose angle maximises tr(R^T B) in closed form."""
    d = det3(m)
    if d < 0:
        raise Invalid('reflection')
    if d == 0:
        raise Invalid('singular_matrix')
    a = [[sum(m[k][i] * m[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    c = a[0][0]
    if all(a[i][j] == (c if i == j else 0) for i in range(3) for j in range(3)):
        return [[rsqrt(1 / c, 1) * m[i][j] if c != 1 else m[i][j] for j in range(3)] for i in range(3)], 'exact'
    for n in range(3):
        for k in range(3):
            if m[n][k] != 0 and all(m[n][j] == 0 for j in range(3) if j != k) \
                    and all(m[i][k] == 0 for i in range(3) if i != n):
                rr = [i for i in range(3) if i != n]
                cc = [j for j in range(3) if j != k]
                b00, b01, b10, b11 = m[rr[0]][cc[0]], m[rr[0]][cc[1]], m[rr[1]][cc[0]], m[rr[1]][cc[1]]
                if b00 * b11 - b01 * b10 > 0:
                    p, s = b00 + b11, b10 - b01
                    blk = [[p, -s], [s, p]]
                else:
                    p, s = b00 - b11, b10 + b01
                    blk = [[p, s], [s, -p]]
                x = 1 / (p * p + s * s)
                r = [[Q0] * 3 for _ in range(3)]
                r[n][k] = mpq(sgn(m[n][k]))
                for u in range(2):
                    for v in range(2):
                        r[rr[u]][cc[v]] = rsqrt(x, 1) * blk[u][v] if blk[u][v] else Q0
                return r, 'exact'
    mat = mpmath.matrix([[mf(m[i][j]) for j in range(3)] for i in range(3)])
    u, _, v = mpmath.svd_r(mat)
    r = u * v
    r = [[r[i, j] for j in range(3)] for i in range(3)]
    if all(m[i][j] == m[j][i] for i in range(3) for j in range(i)):
        # symmetric M = Q diag(l) Q^T: its polar factor is Q diag(sign l) Q^T, symmetric and
        # orthogonal, so (det > 0) the identity when M is positive definite (Sylvester's
        # minors, exactly), else a half turn: q0 = 0 exactly
        if m[0][0] > 0 and m[0][0] * m[1][1] - m[0][1] ** 2 > 0:
            return [[Q1 if i == j else Q0 for j in range(3)] for i in range(3)], 'exact'
        return r, 'half_turn'
    return r, 'svd'


def quat_from_rotation(r, half_turn=False):
    """Canonical unit quaternion of the rotation matrix r (entries mpq/Surd/mpf), from the
    rank-one matrix T = 4 q q^T whose entries are linear in r; the pivot column is the one
    with the largest diagonal.  Returns 4 components (mpq 0 where T proves a zero)."""
    t = [[1 + r[0][0] + r[1][1] + r[2][2], r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]],
         [None, 1 + r[0][0] - r[1][1] - r[2][2], r[0][1] + r[1][0], r[0][2] + r[2][0]],
         [None, None, 1 - r[0][0] + r[1][1] - r[2][2], r[1][2] + r[2][1]],
         [None, None, None, 1 - r[0][0] - r[1][1] + r[2][2]]]
    for i in range(4):
        for j in range(i):
            t[i][j] = t[j][i]
    k = max(range(4), key=lambda i: mf(t[i][i]))
    col = [t[i][k] for i in range(4)]
    if half_turn:
        col[0] = Q0
    exact = all(esign(v) is not None for v in col)
    if exact:
        c = canon_sign(col)
        if isinstance(t[k][k], MPQ):       # q_i = c t_ik / (2 sqrt t_kk): a Surd
            return [rsqrt(v * v / (4 * t[k][k]), c * sgn(v)) if esign(v) else Q0 for v in col]
        den = 2 * mpmath.sqrt(mf(t[k][k]))
        return [c * mf(v) / den if esign(v) else Q0 for v in col]
    den = 2 * mpmath.sqrt(mf(t[k][k]))
    q = [Q0 if esign(v) == 0 else mf(v) / den for v in col]
    for v in q:   # canonical sign from the values (an mpf near 0 makes this undecidable)
        if v != 0:
            return [x if v > 0 else -x for x in q]
    return q


# ---------------------------------------------------------------- Euler angles

def parity(i, j):
    return 1 if (j - i) % 3 == 1 else -1


def atan2e(y, x):
    """atan2 of exact-or-mpf arguments, exactly 0 when y is exactly 0 and x > 0."""
    sy, sx = esign(y), esign(x)
    if sy == 0 and sx is not None and sx > 0:
        return Q0
    if sy == 0 and sx is not None and sx < 0:
        return +mp.pi
    return mpmath.atan2(mf(y), mf(x))


def intrinsic_angles(r, i, j, k, lock_first):
    """Angles (a, b, c) with R = R_i(a) R_j(b) R_k(c), read off the matrix entries.
    At gimbal lock the third angle is 0 (lock_first: the first, for an extrinsic
    sequence read backwards).  Returns angles, kappa ('inf' at lock), lock flag."""
    s = parity(i, j)
    l = 3 - i - j
    proper = (k == i)
    if proper:
        lk = [r[i][j], r[i][l]]                  # sin b (cos c, sin c) up to signs
    else:
        lk = [r[i][i], r[i][j]]                  # cos b (cos c, -s sin c)
    ex = [esign(v) for v in lk]
    if None in ex:
        near = max(abs(mf(v)) for v in lk)
        if near < mpf(2) ** (-mp.prec // 2):
            raise Undecidable('gimbal lock of the nearest rotation cannot be decided exactly')
        locked = False
    else:
        locked = ex == [0, 0]
    if locked:
        if proper:
            b = Q0 if esign(r[i][i]) > 0 else +mp.pi
        else:
            b = (mp.pi / 2) * (s * esign(r[i][k]))
        if not lock_first:
            a, c = atan2e(s * r[l][j], r[j][j]), Q0
        else:
            a = Q0
            c = atan2e(s * r[j][i], r[j][j]) if not proper else atan2e(-s * r[j][l], r[j][j])
        return [a, b, c], 'inf', True
    if proper:
        a = atan2e(r[j][i], -s * r[l][i])
        c = atan2e(r[i][j], s * r[i][l])
        sb = mpmath.sqrt(mf(r[i][j]) ** 2 + mf(r[i][l]) ** 2)
        b = atan2e(sb, r[i][i]) if esign(r[i][i]) != 0 else mp.pi / 2
    else:
        a = atan2e(-s * r[j][k], r[k][k])
        c = atan2e(-s * r[i][j], r[i][i])
        sb = mpmath.sqrt(mf(r[i][i]) ** 2 + mf(r[i][j]) ** 2)
        b = atan2e(s * r[i][k], sb) if esign(r[i][k]) != 0 else Q0
    if all(isinstance(v, MPQ) for v in lk):
        kappa = rsqrt(1 / (lk[0] ** 2 + lk[1] ** 2))
    else:
        kappa = 1 / sb
    return [a, b, c], kappa, False


def euler_angles(r, seq):
    """seq = ('intrinsic'|'extrinsic', 'xyz'); extrinsic (i,j,k) with (a,b,c) is intrinsic
    (k,j,i) with (c,b,a) (CONVENTIONS.md s. 13), its lock rule zeroes its own c."""
    kind, axes = seq
    i, j, k = ('xyz'.index(ch) for ch in axes)
    if kind == 'intrinsic':
        return intrinsic_angles(r, i, j, k, False)
    (c, b, a), kappa, locked = intrinsic_angles(r, k, j, i, True)
    return [a, b, c], kappa, locked


class Undecidable(Exception):
    pass


# ---------------------------------------------------------------- trigonometric polynomials

def tp_half(theta, axis):
    """q_axis(theta) = [cos(theta/2), sin(theta/2) e_axis] as four trigonometric polynomials
    {frequency: (re, im)} in e^(i theta/2) (coefficients Gaussian rationals)."""
    w = Fraction(theta) / 2
    cos = {w: (Fraction(1, 2), Fraction(0)), -w: (Fraction(1, 2), Fraction(0))}
    sin = {w: (Fraction(0), Fraction(-1, 2)), -w: (Fraction(0), Fraction(1, 2))}
    if w == 0:
        cos, sin = {Fraction(0): (Fraction(1), Fraction(0))}, {}
    q = [cos, {}, {}, {}]
    q[axis + 1] = sin
    return q


def tp_add(p, r, sign=1):
    out = dict(p)
    for f, (a, b) in r.items():
        x, y = out.get(f, (0, 0))
        out[f] = (x + sign * a, y + sign * b)
        if out[f] == (0, 0):
            del out[f]
    return out


def tp_mul(p, r):
    out = {}
    for f1, (a, b) in p.items():
        for f2, (c, d) in r.items():
            out = tp_add(out, {f1 + f2: (a * c - b * d, a * d + b * c)})
    return out


def tp_hmul(a, b):
    m = lambda u, v: tp_mul(u, v)
    s = lambda *ts: _tp_sum(ts)
    return [s((m(a[0], b[0]), 1), (m(a[1], b[1]), -1), (m(a[2], b[2]), -1), (m(a[3], b[3]), -1)),
            s((m(a[0], b[1]), 1), (m(a[1], b[0]), 1), (m(a[2], b[3]), 1), (m(a[3], b[2]), -1)),
            s((m(a[0], b[2]), 1), (m(a[1], b[3]), -1), (m(a[2], b[0]), 1), (m(a[3], b[1]), 1)),
            s((m(a[0], b[3]), 1), (m(a[1], b[2]), 1), (m(a[2], b[1]), -1), (m(a[3], b[0]), 1))]


def _tp_sum(terms):
    out = {}
    for p, s in terms:
        out = tp_add(out, p, s)
    return out


# ---------------------------------------------------------------- the operations

# No domain (CONVENTIONS.md s. 12: they propagate NaN and infinity), derivative being
# polynomial too: a non-finite input to one of these is not a recheckable test.
POLYNOMIAL = {'add', 'subtract', 'scale', 'conjugate', 'product', 'squared_norm', 'norm',
              'derivative'}
QUAT_IN = {'a', 'b', 'q', 'q_desired'}
QUAT_OUT = {'q', 'q_dot'}

# How each operation is recomputed (printed in the report).  'exact' = gmpy2 rationals;
# 'surd' = a + b sqrt(x) rounded by integer square roots; 'mpmath' = two evaluations.
_RAT = 'exact rationals'
ROUTES = {
    'add': _RAT, 'subtract': _RAT, 'scale': _RAT, 'conjugate': _RAT, 'squared_norm': _RAT,
    'inverse': _RAT + ' (conj / |a|^2)',
    'product': _RAT + ' (Hamilton; Shuster as b (.) a); scale exact surd',
    'norm': 'exact surd sqrt(|a|^2)', 'normalize': 'exact surds sign(a_i) sqrt(a_i^2/|a|^2)',
    'rotate': _RAT + ' (q [0,v] q* / |q|^2)', 'to_matrix': _RAT + ' (columns q e_c q* / |q|^2)',
    'error_quaternion': _RAT, 'derivative': _RAT,
    'from_axis_angle': 'mpmath cos/sin; zeros exact',
    'from_two_vectors': 'mpmath sqrt((s + d) / 2s), c / sqrt(2 s (s + d)) (Lagrange for d < 0); '
                        'parallel, antiparallel and zeros exact',
    'to_axis_angle': 'axis exact surds; angle mpmath 4 atan(|v| / (|q| + |w|))',
    'from_matrix': 'nearest rotation exact (orthogonal, cI, cross, symmetric) or mpmath SVD; '
                   'quaternion from the rank-one 4 q q^T',
    'exp': 'mpmath', 'log': 'mpmath (half-angle atan); ln|q| = 0 iff |q|^2 = 1',
    'from_rotation_vector': 'mpmath', 'to_rotation_vector': 'mpmath (half-angle atan)',
    'propagate': 'mpmath cos|u| q + sin|u|/|u| q [0,u]; zeros exact',
    'slerp': 'mpmath sin-weighted form; t = 0, 1 exact surds; zeros exact (2t integer)',
    'angle_between': 'mpmath half-angle atan of conj(a) b',
    'from_euler_<seq>': 'mpmath product; zeros by Lindemann-Weierstrass (exact)',
    'to_euler_<seq>': 'mpmath atan2 of the exact rational matrix; lock, 0, pi exact',
    'matrix_to_euler_<seq>': 'nearest rotation as from_matrix, angles read off it',
    'to_rodrigues': _RAT, 'from_rodrigues': 'exact surds',
    'compose_rodrigues': _RAT + ' ([1,g2] (.) [1,g1]); scale mpmath',
    'rodrigues_rate': _RAT + ' (d/dt of v/q0 along q\' = q [0,w]/2); scale mpmath',
    'to_mrp': 'exact surds c v (|q| - |w|) / |v|^2', 'from_mrp': _RAT, 'mrp_shadow': _RAT,
    'mrp_rate': _RAT + ' (d/dt of v/(1+q0)); scale mpmath',
}


def _unit(a):
    """a / |a| component-wise, exactly (Surds)."""
    n = n2(a)
    return [rsqrt(x * x / n, sgn(x)) for x in a]


def _norm(a):
    return mpmath.sqrt(mf(n2(a)))


def _half_angle_atan(y2, x2, xs):
    """atan2(sqrt(y2), xs sqrt(x2)) for rationals y2 > 0, x2 >= 0 by the half-angle tangent
    (not CONVENTIONS.md's atan2): phi = 2 atan(|y| / (r + |x|)), r = hypot, mirrored for x < 0."""
    y, r = mpmath.sqrt(mf(y2)), mpmath.sqrt(mf(y2 + x2))
    phi = 2 * mpmath.atan(y / (r + mpmath.sqrt(mf(x2))))
    return phi if xs >= 0 else mp.pi - phi


def compute(op, conv, inp):
    """Exact answer of one test: ('valid', outputs, scale) or ('acceptable', [outputs..],
    scale); outputs maps each output name to its components in the group's storage order.
    Raises Invalid(kind) for input outside the domain."""
    last = conv.get('storage') == 'scalar_last'
    x = {k: (tuple(v[3:] + v[:3]) if last and k in QUAT_IN else tuple(v)) for k, v in inp.items()}
    res = _dispatch(op, conv, x)
    kind, outs, scale = res if len(res) == 3 else (res[0], res[1], None)

    def store(o):
        return {k: ((list(v[1:]) + [v[0]]) if last and k in QUAT_OUT else list(v)) for k, v in o.items()}
    outs = [store(o) for o in outs] if kind == 'acceptable' else store(outs)
    return kind, outs, scale


def _dispatch(op, conv, x):
    hamilton = conv.get('product', 'hamilton') == 'hamilton'
    passive = conv.get('sense') == 'passive'
    if op.startswith(('from_euler_', 'to_euler_', 'matrix_to_euler_')):
        head, kind, axes = op.rsplit('_', 2)
        return _euler(head, (kind, axes), x)
    if op in ('add', 'subtract'):
        s = 1 if op == 'add' else -1
        return 'valid', {'q': [p + s * r for p, r in zip(x['a'], x['b'])]}
    if op == 'scale':
        return 'valid', {'q': scal(x['s'][0], x['a'])}
    if op == 'conjugate':
        return 'valid', {'q': conj(x['a'])}
    if op == 'product':
        a, b = x['a'], x['b']
        # Shuster's a (x) b is b (.) a (CONVENTIONS.md s. 2)
        return 'valid', {'q': hmul(a, b) if hamilton else hmul(b, a)}, rsqrt(n2(a) * n2(b))
    if op == 'squared_norm':
        return 'valid', {'s': [n2(x['a'])]}
    if op == 'norm':
        return 'valid', {'s': [rsqrt(n2(x['a']))]}
    need_q = {'normalize': 'a', 'inverse': 'a', 'log': 'a', 'to_axis_angle': 'q', 'rotate': 'q',
              'to_matrix': 'q', 'to_rotation_vector': 'q', 'error_quaternion': 'q_desired',
              'to_rodrigues': 'q', 'to_mrp': 'q'}
    if op in need_q and not any(x[need_q[op]]):
        raise Invalid('zero_quaternion')
    if op == 'normalize':
        return 'valid', {'q': _unit(x['a'])}
    if op == 'inverse':
        a = x['a']
        return 'valid', {'q': scal(1 / n2(a), conj(a))}
    if op == 'rotate':
        q, v = x['q'], (Q0,) + x['v']
        r = hmul(hmul(conj(q), v), q) if passive else hmul(hmul(q, v), conj(q))
        return 'valid', {'v': scal(1 / n2(q), r[1:])}, rsqrt(n2(x['v']))
    if op == 'to_matrix':
        q = x['q']
        nm = rot_numerators(q)
        m = [[(nm[c][r] if passive else nm[r][c]) / n2(q) for c in range(3)] for r in range(3)]
        return 'valid', {'m': [e for row in m for e in row]}, Q1
    if op == 'from_matrix':
        m = [list(x['m'][3 * r:3 * r + 3]) for r in range(3)]
        r, how = nearest_rotation(m)
        if passive:   # A = R^T: the quaternion whose active matrix is the transpose
            r = [[r[c][rr] for c in range(3)] for rr in range(3)]
        return 'valid', {'q': quat_from_rotation(r, how == 'half_turn')}
    if op == 'error_quaternion':
        q, qd = x['q'], x['q_desired']
        inv = scal(1 / n2(qd), conj(qd))
        # eq. 23: q (x) qd^-1 = qd^-1 (.) q for Shuster (CONVENTIONS.md s. 8)
        return 'valid', {'q': hmul(q, inv) if hamilton else hmul(inv, q)}, rsqrt(n2(q) / n2(qd))
    if op == 'derivative':
        q, w = x['q'], x['w']
        return 'valid', {'q_dot': scal(HALF, hmul(q, (Q0,) + w))}, rsqrt(n2(q) * n2(w) / 4)
    if op == 'from_two_vectors':
        # CONVENTIONS.md s. 15, by another route than the reference's: with s = |a||b|,
        # d = a.b and c = a x b, |X|^2 = 2 s (s + d) for X = [s + d, c], so q0 =
        # sqrt((s + d) / (2 s)) and q_i = c_i / sqrt(2 s (s + d)); for d < 0, s + d =
        # |c|^2 / (s - d) (Lagrange, exact rationals). c = 0 decides parallel and
        # antiparallel exactly; a zero component of c is an exact zero.
        a, b = x['a'], x['b']
        if not any(a) or not any(b):
            raise Invalid('zero_axis')
        c = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
        d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
        if not any(c):
            if d > 0:
                return 'valid', {'q': [Q1, Q0, Q0, Q0]}
            # the half turn about a x e_k, e_k the basis vector of a's smallest |component|
            # (first of ties), its first non-zero component positive
            k = min(range(3), key=lambda i: (abs(a[i]), i))
            e = [Q0, Q0, Q0]
            e[k] = Q1
            n = (a[1] * e[2] - a[2] * e[1], a[2] * e[0] - a[0] * e[2], a[0] * e[1] - a[1] * e[0])
            first = next(v for v in n if v != 0)
            return 'valid', {'q': [Q0] + [v * sgn(first) for v in _unit(n)]}
        c2 = n2(c)
        s = mpmath.sqrt(mf(n2(a) * n2(b)))
        spd = mf(c2) / (s - mf(d)) if d < 0 else s + mf(d)
        den = mpmath.sqrt(2 * s * spd)
        return 'valid', {'q': [mpmath.sqrt(spd / (2 * s))] + [mf(v) / den if v else Q0 for v in c]}
    if op == 'from_axis_angle':
        n, th = x['axis'], x['angle'][0]
        if not any(n):
            raise Invalid('zero_axis')
        if th == 0:
            return 'valid', {'q': [Q1, Q0, Q0, Q0]}
        h = mf(th) / 2
        c, s = mpmath.cos(h), mpmath.sin(h) / _norm(n)
        return 'valid', {'q': [c] + [s * mf(e) if e else Q0 for e in n]}
    if op == 'to_axis_angle':
        q = x['q']
        w, v = q[0], q[1:]
        if not any(v):
            return 'valid', {'axis': [Q1, Q0, Q0], 'angle': [Q0]}, Q1
        axis = _unit(v)
        if w == 0:
            c = canon_sign(axis)
            alts = [{'axis': [e * c * s for e in axis], 'angle': [+mp.pi]} for s in (1, -1)]
            return 'acceptable', alts, Q1
        ang = 2 * _half_angle_atan(n2(v), w * w, 1)
        return 'valid', {'axis': [e * sgn(w) for e in axis], 'angle': [ang]}, Q1
    if op == 'exp':
        a = x['a']
        w, v = a[0], a[1:]
        ew = Q1 if w == 0 else mpmath.exp(mf(w))
        if not any(v):
            return 'valid', {'q': [ew, Q0, Q0, Q0]}, ew
        th = _norm(v)
        s = mf(ew) * mpmath.sin(th) / th
        return 'valid', {'q': [mf(ew) * mpmath.cos(th)] + [s * mf(e) if e else Q0 for e in v]}, ew
    if op == 'log':
        a = x['a']
        w, v = a[0], a[1:]
        # ln|q|: near 1, log1p of the exact |q|^2 - 1 (no cancellation for a near-unit q)
        e = n2(a) - 1
        l0 = Q0 if e == 0 else (mpmath.log1p(mf(e)) if abs(e) < HALF else mpmath.log(mf(e + 1))) / 2
        if not any(v):
            # a negative real: the principal log has the axis (1, 0, 0) and the angle pi
            phi = Q0 if w > 0 else +mp.pi
            out = [l0, phi, Q0, Q0]
        else:
            phi = _half_angle_atan(n2(v), w * w, sgn(w))
            nv = _norm(v)
            out = [l0] + [phi * mf(e) / nv if e else Q0 for e in v]
        mag = mpmath.sqrt(mf(l0) ** 2 + mf(phi) ** 2)
        # Which side of 1 |log a| is on (the scale is max(1, |log a|)): mag is within a
        # few dozen ulps at mp.prec of it (l0 and phi a few each, the squares, sum and
        # square root one each), far inside the gap 2^(-prec/2), so a side decided
        # outside the gap is right; a decision margin, wider than needed, which leaves
        # the cases nearer 1 undecided rather than deciding them wrong.
        gap = mpf(2) ** (-mp.prec // 2)
        scale = Q1 if mag < 1 - gap else (mag if mag > 1 + gap else ('undecided', '|log a| = 1 to working precision'))
        return 'valid', {'q': out}, scale
    if op == 'from_rotation_vector':
        r = x['r']
        if not any(r):
            return 'valid', {'q': [Q1, Q0, Q0, Q0]}
        th = _norm(r)
        s = mpmath.sin(th / 2) / th
        return 'valid', {'q': [mpmath.cos(th / 2)] + [s * mf(e) if e else Q0 for e in r]}
    if op == 'to_rotation_vector':
        q = x['q']
        w, v = q[0], q[1:]
        if not any(v):
            return 'valid', {'r': [Q0, Q0, Q0]}, Q1
        axis = _unit(v)
        if w == 0:
            c = canon_sign(axis)
            return 'acceptable', [{'r': [mp.pi * mf(e) * c * s if e else Q0 for e in axis]}
                                  for s in (1, -1)], Q1
        ang = 2 * _half_angle_atan(n2(v), w * w, 1)
        return 'valid', {'r': [ang * mf(e) * sgn(w) if e else Q0 for e in axis]}, Q1
    if op == 'propagate':
        q, u = x['q'], scal(x['dt'][0] / 2, x['w'])
        if not any(u):
            return 'valid', {'q': list(q)}, rsqrt(n2(q))
        th = _norm(u)
        p = hmul(q, (Q0,) + u)
        c, s = mpmath.cos(th), mpmath.sin(th) / th
        # q (.) exp([0, u]) = cos|u| q + sin|u|/|u| q (.) [0, u]; a component is 0 only if
        # both of its terms are (|u| is algebraic and non-zero, so tan|u| is transcendental)
        return 'valid', {'q': [c * mf(a) + s * mf(b) if a or b else Q0 for a, b in zip(q, p)]}, rsqrt(n2(q))
    if op == 'slerp':
        return _slerp(x['a'], x['b'], x['t'][0])
    if op == 'angle_between':
        a, b = x['a'], x['b']
        if not any(a) or not any(b):
            raise Invalid('zero_quaternion')
        d = hmul(conj(a), b)
        if not any(d[1:]):
            return 'valid', {'angle': [Q0]}, Q1
        if d[0] == 0:
            return 'valid', {'angle': [+mp.pi]}, Q1
        return 'valid', {'angle': [2 * _half_angle_atan(n2(d[1:]), d[0] ** 2, 1)]}, Q1
    return _parameters(op, x)


def _slerp(a, b, t):
    if not any(a) or not any(b):
        raise Invalid('zero_quaternion')
    dot = sum(p * r for p, r in zip(a, b))

    def one(bp):
        d = hmul(conj(a), bp)
        if not any(d[1:]) or t == 0:
            return {'q': _unit(a)}
        if t == 1:
            return {'q': _unit(bp)}
        # the classical sin-weighted form (not CONVENTIONS.md's q0 (q0^-1 q1)^t)
        om = mpmath.atan2(_norm(d[1:]), mf(d[0]))
        so = mpmath.sin(om)
        ca = mpmath.sin((1 - mf(t)) * om) / (so * _norm(a))
        cb = mpmath.sin(mf(t) * om) / (so * _norm(bp))
        out = []
        half = 2 * t == int(2 * t) and abs(t) <= 64
        if half:
            m = int(t.numerator // t.denominator)
            e0 = hmul(a, qpow(d, m))
            e1 = hmul(e0, d)
        for k in range(4):
            if a[k] == 0 and bp[k] == 0:
                out.append(Q0)
            elif half and (e0[k] == 0 if t == int(t) else esign(surd(e1[k], e0[k], n2(d))) == 0):
                # t integer: the result is a D^t / |.|; t = m + 1/2: a D^m (|D| + D) / |.|
                out.append(Q0)
            else:
                out.append(ca * mf(a[k]) + cb * mf(bp[k]))
        return {'q': out}
    if dot == 0:
        return 'acceptable', [one(b), one(scal(-1, b))]
    return 'valid', one(b if dot > 0 else scal(-1, b))


def _euler(head, seq, x):
    kind, axes = seq
    if head == 'from_euler':
        ang = x['angles']
        order = [0, 1, 2] if kind == 'intrinsic' else [2, 1, 0]
        ax = ['xyz'.index(ch) for ch in axes]
        # a component is exactly 0 iff its expansion in e^(i w) over rational frequencies
        # w cancels term by term (Lindemann-Weierstrass)
        tq, nq = None, None
        for idx in order:
            f = tp_half(ang[idx], ax[idx])
            h = mf(ang[idx]) / 2
            fq = [mpmath.cos(h), Q0, Q0, Q0]
            fq[ax[idx] + 1] = mpmath.sin(h)
            tq = f if tq is None else tp_hmul(tq, f)
            nq = fq if nq is None else hmul(nq, fq)
        out = []
        for tpc, v in zip(tq, nq):
            if not tpc:
                out.append(Q0)
            elif list(tpc) == [0] and tpc[0][1] == 0:
                out.append(mpq(tpc[0][0]))
            else:
                out.append(v)
        return 'valid', {'q': out}
    if head == 'to_euler':
        q = x['q']
        if not any(q):
            raise Invalid('zero_quaternion')
        nm = rot_numerators(q)
        r = [[e / n2(q) for e in row] for row in nm]
    else:
        m = [list(x['m'][3 * i:3 * i + 3]) for i in range(3)]
        r, _ = nearest_rotation(m)
    ang, kappa, _ = euler_angles(r, seq)
    return 'valid', {'angles': ang}, kappa


def _parameters(op, x):
    if op == 'to_rodrigues':
        q = x['q']
        if q[0] == 0:
            raise Invalid('parameter_singularity')
        g = scal(1 / q[0], q[1:])
        return 'valid', {'g': g}, rsqrt(n2(g))
    if op == 'from_rodrigues':
        g = x['g']
        den = 1 + n2(g)
        return 'valid', {'q': [rsqrt(1 / den)] + [rsqrt(e * e / den, sgn(e)) for e in g]}
    if op == 'compose_rodrigues':
        g2, g1 = x['g2'], x['g1']
        # g of "first g1, then g2" from the quaternions [1, g2] (.) [1, g1]
        q = hmul((Q1,) + g2, (Q1,) + g1)
        if q[0] == 0:
            raise Invalid('parameter_singularity')
        g = scal(1 / q[0], q[1:])
        n1, nn2, ng = _norm(g1), _norm(g2), _norm(g)
        s = (n1 + nn2 + n1 * nn2 + ng * (1 + n1 * nn2)) / abs(mf(q[0]))
        return 'valid', {'g': g}, s
    if op in ('rodrigues_rate', 'mrp_rate'):
        w = x['w']
        if op == 'rodrigues_rate':
            q, par = (Q1,) + x['g'], x['g']                  # g = v / q0 for any scale of q
        else:
            p = x['p']
            den = 1 + n2(p)
            q, par = ((1 - n2(p)) / den,) + scal(2 / den, p), p   # from_mrp(p), unit
        qd = scal(HALF, hmul(q, (Q0,) + w))                   # q' = 1/2 q (.) [0, w]
        if op == 'rodrigues_rate':                            # (v / q0)' with q0 = 1
            rate = [qd[i + 1] - q[i + 1] * qd[0] for i in range(3)]
            k = 2
        else:                                                 # (v / (1 + q0))'
            c = 1 + q[0]
            rate = [(qd[i + 1] * c - q[i + 1] * qd[0]) / (c * c) for i in range(3)]
            k = 4
        if not any(w):
            scale = Q0
        else:
            scale = (1 + _norm(par)) ** 2 * _norm(w) / k
        return 'valid', {'g_dot' if op == 'rodrigues_rate' else 'p_dot': rate}, scale
    if op == 'to_mrp':
        q = x['q']
        w, v = q[0], q[1:]
        if not any(v):
            return 'valid', {'p': [Q0, Q0, Q0]}, Q1
        if w == 0:
            p = _unit(v)
            c = canon_sign(p)
            return 'acceptable', [{'p': [e * c * s for e in p]} for s in (1, -1)], Q1
        # p = c v / (|q| + |w|) = c v (|q| - |w|) / |v|^2 (c = sign w, the canonical q)
        c, nv = sgn(w), n2(v)
        return 'valid', {'p': [surd(-c * e * abs(w) / nv, c * e / nv, n2(q)) if e else Q0
                               for e in v]}, Q1
    if op == 'from_mrp':
        p = x['p']
        den = 1 + n2(p)
        return 'valid', {'q': [(1 - n2(p)) / den] + [2 * e / den for e in p]}
    if op == 'mrp_shadow':
        p = x['p']
        if not any(p):
            raise Invalid('parameter_singularity')
        return 'valid', {'p': scal(-1 / n2(p), p)}
    raise KeyError(op)
