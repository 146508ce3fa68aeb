#!/usr/bin/python3
"""Independent recheck of quatref's golden test vectors (vectors/*.json).

Usage: /usr/bin/python3 tests/recheck_vectors.py VECTORS_DIR [--jobs N]
           [--only FAMILY_OR_OPERATION ...] [--verbose]

Written as an outside user would: from vectors/README.md, reference/CONVENTIONS.md and the
JSON files only, sharing no code with the generator (see recheck_ops.py for the routes).
For every test it recomputes the result kind (and the rule an invalid input breaks, the
ambiguity of an acceptable one), every 'exact' digit (the exact value correctly rounded to 44
significant digits, ties to even, "0" only for an exact zero), every 'expected' value
(correctly rounded once to binary64, or binary32 for "precision": "binary32" groups), the
'scale', and the canonical choices visible in the stored values (Euler ranges and the
gimbal-lock rule c = 0, the canonical quaternion sign, axis-angle and MRP ranges).

A digit is compared only when the recomputation decides it: exactly (rationals, surds), or
by two mpmath evaluations at clearly different precisions whose whole difference interval
rounds to one value.  Otherwise the test is reported as undecided, with the reason, never
as agreeing or disagreeing.  Each disagreement is one line: file, id, operation, convention,
field, stored value, recomputed value.

Exit status: 0 every test agrees, 1 some disagree, 2 usage or I/O error.
"""

import argparse
import fnmatch
import json
import math
import multiprocessing
import os
import re
import sys
import time
from collections import Counter, defaultdict
from decimal import Decimal

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.set_int_max_str_digits(0)    # exact values of 2^-4000 and below are long
import mpmath                                   # noqa: E402
from mpmath import mp                           # noqa: E402
from gmpy2 import mpq, mpz                      # noqa: E402
import recheck_ops as ops                       # noqa: E402
from recheck_ops import MPQ, Surd, Invalid, Undecidable  # noqa: E402

# Two evaluations per precision pair; the second pair only when the first leaves a digit
# undecided.  Every compared digit must agree between the two evaluations of a pair.
PRECISIONS = ((320, 640), (1280, 2560))
BIN64, BIN32, DEC44 = ('bin', 53, -1022, 1023), ('bin', 24, -126, 127), ('dec', 44)
EXACT_RE = re.compile(r'^-?[1-9]\.\d{43}e[+-]\d+$')
# pi to 60 digits; the stored angles are 44-digit roundings, so a range end is compared with
# its own 44-digit rounding (pi itself is stored as 3.14...1694 > pi)
PI60 = mpq(*Decimal('3.14159265358979323846264338327950288419716939937510582097494459')
           .as_integer_ratio())
REASONS = {'non_finite': ('nan or infinite',), 'zero_quaternion': ('zero quaternion',),
           'zero_axis': ('zero axis', 'is the zero vector'), 'reflection': ('det < 0', 'reflection'),
           'singular_matrix': ('det = 0', 'singular'),
           'parameter_singularity': ('has no rodrigues', 'turns by pi', 'no shadow')}


class Undecided(Exception):
    pass


# ---------------------------------------------------------------- exact rounding

def _floor_log2(a):
    n, d = a.numerator, a.denominator
    e = n.bit_length() - d.bit_length()
    if (n << max(-e, 0)) < (d << max(e, 0)):
        e -= 1
    return e


def _pow(b, e):
    return mpq(b) ** e if e >= 0 else 1 / mpq(b) ** (-e)


def _round_int(y):
    """y rounded to an integer, ties to even."""
    n = y.numerator // y.denominator
    r = y - n
    return n + 1 if r > mpq(1, 2) or (r == mpq(1, 2) and n % 2) else n


def _floor_log10(a):
    e = int(math.floor(_floor_log2(a) * 0.30102999566398120))
    while _pow(10, e) > a:
        e -= 1
    while _pow(10, e + 1) <= a:
        e += 1
    return e


def round_rat(x, fmt):
    """The rational x correctly rounded.  Decimal: to 44 significant digits, returned as
    (sign, n, e) with 10^43 <= n < 10^44 and value sign * n * 10^(e - 43), (0, 0, 0) for 0.
    Binary (precision, emin, emax): an mpq, with the format's subnormals; 'inf'/'-inf' on
    overflow."""
    if x == 0:
        return (0, 0, 0) if fmt[0] == 'dec' else mpq(0)
    s, a = (1 if x > 0 else -1), abs(x)
    if fmt[0] == 'dec':
        e = _floor_log10(a)
        n = _round_int(a / _pow(10, e - fmt[1] + 1))
        if n == 10 ** fmt[1]:
            n, e = n // 10, e + 1
        return (s, int(n), e)
    _, p, emin, emax = fmt
    q = _pow(2, max(_floor_log2(a), emin) - p + 1)
    v = _round_int(a / q) * q
    if v >= _pow(2, emax + 1):
        return 'inf' if s > 0 else '-inf'
    return s * v


DEC_RE = re.compile(r'^(-?)(\d)\.(\d*)e([+-]\d+)$')


def parse_dec(text):
    """A stored exact string as (sign, n, e) like round_rat's (None if malformed)."""
    if text == '0':
        return (0, 0, 0)
    m = DEC_RE.match(text)
    if not m:
        return None
    digits = (m.group(2) + m.group(3)).rstrip('0') or '0'
    if digits == '0' or len(digits) > 44 or m.group(2) == '0':
        return None
    return (-1 if m.group(1) else 1, int(digits.ljust(44, '0')), int(m.group(4)))


def _dec_q(d):
    return d[0] * d[1] * _pow(10, d[2] - 43)


def show_dec(d):
    if isinstance(d, str) or d == (0, 0, 0):
        return '0' if d == (0, 0, 0) else d
    s, n, e = d
    t = str(n)
    return '%s%s.%se%s%02d' % ('-' if s < 0 else '', t[0], t[1:], '-' if e < 0 else '+', abs(e))


def mpf_to_q(v):
    sign, man, exp, _ = v._mpf_
    if not man:
        return mpq(0)
    r = mpq(mpz(man) << exp) if exp >= 0 else mpq(mpz(man), mpz(1) << -exp)
    return -r if sign else r


def mpf2(e):
    return mpmath.mpf(2) ** e


PI44, HALF_PI44 = (_dec_q(round_rat(PI60 / k, DEC44)) for k in (1, 2))
HUGE_BITS = 2 ** 14   # beyond 2^+-16384 a value is neither a double nor a float: kept as mpf


class Value:
    """A recomputed component: exact (mpq, Surd), or mpmath values at two precisions whose
    difference bounds the error of the more precise one (plus 2^-p1 relative)."""

    def __init__(self, v1, v2, p1):
        self.kind = 'rational' if isinstance(v2, MPQ) else ('surd' if isinstance(v2, Surd) else 'mpmath')
        self.v, self.v1, self.p1, self.huge = v2, v1, p1, False
        if self.kind != 'mpmath':
            return
        if not mpmath.isfinite(v2) or not mpmath.isfinite(v1):
            raise Undecided('non-finite intermediate')
        if v2 != 0 and abs(mpmath.log(abs(v2), 2)) > HUGE_BITS:
            # e.g. e^w for w = -2^24: far outside both formats, yet its digits are defined.
            # 2^-100 is a gate, not an error bound (_rounded_huge bounds the error by
            # |m2 - m1| itself): two evaluations 2^-100 apart could not decide 44 digits
            # (146 bits) anyway, so it refuses only values that are unstable.
            if v1 == 0 or mpmath.sign(v1) != mpmath.sign(v2) or abs(v1 / v2 - 1) > mpf2(-100):
                raise Undecided('unstable value beyond every exponent range')
            self.huge = True
            self.mid = mpq(int(mpmath.sign(v2)))
            return
        m = mpf_to_q(v2)
        err = abs(m - mpf_to_q(mpmath.mpf(v1))) + abs(m) * _pow(2, -p1)
        self.lo, self.hi, self.mid = m - err, m + err, m

    def rounded(self, fmt):
        if self.kind == 'rational':
            return round_rat(self.v, fmt)
        if self.kind == 'surd':
            if self.v.b == 0 or self.v.x == 0:
                return round_rat(self.v.a, fmt)
            for bits in (256, 1024, 4096, 16384):   # an irrational Surd is never a boundary
                lo, hi = self.v.bounds(bits)
                r1, r2 = round_rat(lo, fmt), round_rat(hi, fmt)
                if r1 == r2:
                    return r1
            raise Undecided('surd on a rounding boundary to 16384 bits')
        if self.huge:
            return self._rounded_huge(fmt)
        if self.lo <= 0 <= self.hi:
            raise Undecided('indistinguishable from 0 and not proved 0')
        r1, r2 = round_rat(self.lo, fmt), round_rat(self.hi, fmt)
        if r1 != r2:
            raise Undecided('within %.1e (relative) of a rounding boundary'
                            % float((self.hi - self.lo) / abs(self.mid)))
        return r1

    def _rounded_huge(self, fmt):
        v1, v2 = abs(self.v1), abs(self.v)
        sg = int(mpmath.sign(self.v))
        if fmt[0] == 'bin':
            return mpq(0) if v2 < 1 else ('inf' if sg > 0 else '-inf')
        with mpmath.workprec(mpmath.mp.prec + 64 + HUGE_BITS.bit_length() * 2):
            e = int(mpmath.floor(mpmath.log10(v2)))
            m2, m1 = (v2 / mpmath.mpf(10) ** e, v1 / mpmath.mpf(10) ** e)
        if not 1 <= m2 < 10:
            raise Undecided('decimal exponent of a huge value')
        # The mantissas at W = prec + 94 bits: 10^e by at most 2 log2|e| + 2 < 64
        # roundings (|e| < 2^31) and the division, 65 2^-W relative each, so |m2 - m1|
        # bounds (v2 - v1)/10^e to 130 2^-W m2, and Value's bound on v2 (|v2 - v1| +
        # |v2| 2^-p1) carries over as |m2 - m1| + m2 (2^-p1 + 195 2^-W), with 195 2^-W <
        # 2^-(p1 + 80) (prec >= p1).
        m2q = mpf_to_q(m2)
        err = abs(m2q - mpf_to_q(m1)) + m2q * (_pow(2, -self.p1) + _pow(2, -self.p1 - 80))
        r1, r2 = round_rat(m2q - err, fmt), round_rat(m2q + err, fmt)
        if r1 != r2:
            raise Undecided('huge value within a rounding boundary')
        return (sg, r1[1], r1[2] + e)

    def sign(self):
        """Exact for rational and Surd values; for mpmath ones called only once rounded(),
        which refuses an interval holding 0, has succeeded."""
        if self.kind == 'rational':
            return ops.sgn(self.v)
        return self.v.sign() if self.kind == 'surd' else ops.sgn(self.mid)


# ---------------------------------------------------------------- one test

def _parse_inputs(t):
    inp, nonfinite = {}, False
    for k, vs in t['input'].items():
        out = []
        for s in vs:
            f = float.fromhex(s) if s not in ('inf', '-inf', 'nan') else float(s)
            if not math.isfinite(f):
                nonfinite = True
                out.append(None)
            else:
                out.append(mpq(f))
        inp[k] = out
    return inp, nonfinite


def _reason_kind(reason):
    low = (reason or '').lower()
    for kind, keys in REASONS.items():
        if any(k in low for k in keys):
            return kind
    return 'unknown'


def _merge(r1, r2, p1):
    """Pair two evaluations of one answer into Values."""
    if isinstance(r2, dict):
        return {k: [Value(a, b, p1) for a, b in zip(r1[k], r2[k])] for k in r2}
    return [_merge(a, b, p1) for a, b in zip(r1, r2)]


class Checker:
    def __init__(self, task):
        self.file, self.op, self.conv, self.t = task
        self.fmt = BIN32 if self.conv.get('precision') == 'binary32' else BIN64
        self.dis, self.und, self.notes, self.kinds = [], [], [], set()

    def run(self):
        t = self.t
        inp, nonfinite = _parse_inputs(t)
        if nonfinite:
            if self.op in ops.POLYNOMIAL:
                self.und.append(('input', 'non-finite input to an operation without a domain'))
                return self
            self._kind(('invalid', 'non_finite'))
            return self
        for n, (p1, p2) in enumerate(PRECISIONS):
            last = n == len(PRECISIONS) - 1
            self.dis, self.und, self.notes = [], [], []
            if n:
                self.kinds.add('escalated')
            try:
                mp.prec = p1
                k1, o1, s1 = ops.compute(self.op, self.conv, inp)
                mp.prec = p2
                k2, o2, s2 = ops.compute(self.op, self.conv, inp)
            except Invalid as e:
                self._kind(('invalid', e.args[0]))
                return self
            except Undecidable as e:
                if last:
                    self.und.append(('all', str(e)))
                    return self
                continue
            if not self._kind((k2,)):
                return self
            try:
                outs = _merge(o1, o2, p1)
            except Undecided as e:
                self.und.append(('all', str(e)))
                if last:
                    return self
                continue
            if k2 == 'valid':
                self._compare(t['expected'], t['exact'], outs, '')
            else:
                # the two documented ambiguities: slerp's two arcs at a . b = 0, and the axis
                # sign of a half turn (w = 0)
                amb = 'EitherArcAtOrthogonal' if self.op == 'slerp' else 'EitherAxisSignAtPi'
                if t.get('ambiguity') != amb:
                    self.dis.append(('result kind (ambiguity)', t.get('ambiguity'), amb))
                self._alternatives(t['alternatives'], outs)
            self._scale(s1, s2, p1)
            self._canonical(s2)
            if not self.und or last:
                return self
        return self

    # -- result kind
    def _kind(self, mine):
        stored = self.t['result']
        if mine[0] == 'invalid':
            if stored != 'invalid':
                self.dis.append(('result kind', stored, 'invalid (%s)' % mine[1]))
            elif _reason_kind(self.t.get('reason')) != mine[1]:
                self.dis.append(('result kind (reason)', self.t.get('reason'), mine[1]))
            self.kinds.add('rule')
            return False
        if stored != mine[0]:
            self.dis.append(('result kind', stored + (' (%s)' % self.t.get('reason') if stored == 'invalid' else ''),
                             mine[0]))
            return False
        return True

    # -- outputs
    def _compare(self, expected, exact, outs, where):
        names = set(expected) | set(exact) | set(outs)
        for name in sorted(names):
            mine, e_s, x_s = outs.get(name), expected.get(name), exact.get(name)
            if mine is None or e_s is None or x_s is None or not len(mine) == len(e_s) == len(x_s):
                self.dis.append((where + name + ' (shape)', '%s/%s' % (e_s, x_s), 'length %s' % (mine and len(mine))))
                continue
            for i, v in enumerate(mine):
                self.kinds.add(v.kind)
                self._component('%s%s[%d]' % (where, name, i), v, e_s[i], x_s[i])

    def _component(self, field, v, e_str, x_str):
        try:
            d = v.rounded(DEC44)
            if x_str != '0' and not EXACT_RE.match(x_str):
                self.dis.append((field + ' exact digits (format)', x_str, 'not 44 significant digits'))
            if parse_dec(x_str) != d:
                self.dis.append((field + ' exact digits', x_str, show_dec(d)))
        except Undecided as e:
            self.und.append((field + ' exact digits', str(e)))
        try:
            b = v.rounded(self.fmt)
            f = float.fromhex(e_str) if e_str not in ('inf', '-inf', 'nan') else float(e_str)
            stored = ('inf' if f > 0 else '-inf') if math.isinf(f) else (None if math.isnan(f) else mpq(f))
            if self.fmt is BIN32 and isinstance(stored, MPQ) and round_rat(stored, BIN32) != stored:
                self.dis.append((field + ' expected rounding', e_str, 'not a binary32 value'))
            if stored != b:
                self.dis.append((field + ' expected rounding', e_str,
                                 b if isinstance(b, str) else float(b).hex() if self.fmt is BIN64
                                 else float(b).hex() + ' (binary32)'))
            elif b == 0 and e_str.startswith('-') != (v.sign() < 0):
                self.notes.append('signed zero: %s stored %s for %s value' % (
                    field, e_str, ('an exact 0', 'a positive', 'a negative')[v.sign()]))
        except Undecided as e:
            self.und.append((field + ' expected rounding', str(e)))

    def _alternatives(self, alts, mine):
        if len(alts) != len(mine):
            self.dis.append(('alternatives', '%d alternatives' % len(alts), '%d' % len(mine)))
            return
        best = None
        for perm in ([0, 1], [1, 0]) if len(mine) == 2 else [list(range(len(mine)))]:
            save = (self.dis, self.und, self.notes)
            self.dis, self.und, self.notes = [], [], []
            for k, a in enumerate(alts):
                self._compare(a['expected'], a['exact'], mine[perm[k]], 'alternative %d: ' % k)
            trial = (self.dis, self.und, self.notes)
            self.dis, self.und, self.notes = save
            if best is None or len(trial[0]) < len(best[0]):
                best = trial
        self.dis += best[0]
        self.und += best[1]
        self.notes += best[2]

    # -- scale
    def _scale(self, s1, s2, p1):
        stored = self.t.get('scale')
        if stored is None and s2 is None:
            return
        if stored is None or s2 is None:
            self.dis.append(('scale', stored, 'no scale' if s2 is None else 'a scale'))
            return
        if isinstance(s2, tuple):
            self.und.append(('scale', s2[1]))
            return
        try:
            mine = 'inf' if s2 == 'inf' else Value(s1, s2, p1).rounded(self.fmt)
        except Undecided as e:
            self.und.append(('scale', str(e)))
            return
        if mine != 'inf' and mine < _pow(2, self.fmt[2]):
            # vectors/README.md ('scale'): never below the format's smallest normal number
            self.notes.append('scale floored: %s raised to 2^%d' % (float(mine), self.fmt[2]))
            mine = _pow(2, self.fmt[2])
        val = 'inf' if stored == 'inf' else mpq(float.fromhex(stored))
        if val != mine:
            self.dis.append(('scale', stored, mine if mine == 'inf' else float(mine).hex()))

    # -- documented canonical choices, read off the stored exact values themselves
    def _canonical(self, my_scale):
        op, t = self.op, self.t
        pi, hpi = PI44, HALF_PI44
        for alt in ([t] if 'exact' in t else t.get('alternatives', [])):
            if op not in ('to_axis_angle', 'to_mrp', 'to_rotation_vector'):
                break
            x = {k: [mpq(*Decimal(s).as_integer_ratio()) for s in v] for k, v in alt['exact'].items()}
            if op == 'to_axis_angle' and not 0 <= x['angle'][0] <= pi:
                self.dis.append(('canonical: angle in [0, pi]', alt['exact']['angle'], 'out of range'))
            if op == 'to_axis_angle' and x['angle'][0] == 0 and x['axis'] != [1, 0, 0]:
                self.dis.append(('canonical: axis (1, 0, 0) at angle 0', alt['exact']['axis'], '(1, 0, 0)'))
            # The components are 44-digit roundings, each within h = 5e-44 relative of the
            # exact one (half a unit of the 44th digit of a mantissa in [1, 10)), so |p|^2 <= 1
            # is stored as at most (1 + h)^2; |r|^2 <= pi^2 as at most (1 + h)^2 pi^2, against
            # PI44 = pi (1 +- h): at most ((1 + h) / (1 - h))^2 PI44^2.
            h = mpq(5, 10 ** 44)
            if op == 'to_mrp' and sum(e * e for e in x['p']) > (1 + h) ** 2:
                self.dis.append(('canonical: |p| <= 1', alt['exact']['p'], 'out of range'))
            if op == 'to_rotation_vector' and sum(e * e for e in x['r']) > pi * pi * ((1 + h) / (1 - h)) ** 2:
                self.dis.append(('canonical: |r| <= pi', alt['exact']['r'], 'out of range'))
        if 'euler' in op and not op.startswith('from_') and 'exact' in t:
            x = [mpq(*Decimal(s).as_integer_ratio()) for s in t['exact']['angles']]
            axes = op.rsplit('_', 1)[1]
            proper = axes[0] == axes[2]
            # (-pi is excluded, but a stored -3.14...1694 may be the rounding of -pi + 1e-50:
            # only the recomputation can tell; here the closed ranges)
            if not (-pi <= x[0] <= pi and -pi <= x[2] <= pi):
                self.dis.append(('canonical: a, c in (-pi, pi]', t['exact']['angles'], 'out of range'))
            if not ((0 <= x[1] <= pi) if proper else (-hpi <= x[1] <= hpi)):
                self.dis.append(('canonical: b range', t['exact']['angles'][1], 'out of range'))
            if my_scale == 'inf' and x[2] != 0:
                self.dis.append(('canonical: gimbal lock c = 0', t['exact']['angles'][2], 'must be 0'))
        if op == 'from_matrix' and 'exact' in t:
            sig = [Decimal(s) for s in t['exact']['q']]
            if self.conv.get('storage') == 'scalar_last':
                sig = sig[3:] + sig[:3]
            first = next((s for s in sig if s != 0), None)
            if first is not None and first < 0:
                self.dis.append(('canonical: quaternion sign', t['exact']['q'], 'first non-zero must be > 0'))


def check(task):
    try:
        c = Checker(task).run()
    except Exception as e:    # a bug here, not a verdict on the test: reported, exit 2
        c = Checker(task)
        c.dis, c.und, c.notes = [], [('internal error', '%s: %s' % (type(e).__name__, e))], []
        c.kinds = {'error'}
    t = c.t
    conv = '/'.join([c.conv.get('product'), c.conv.get('storage'), c.conv.get('sense')]
                    + ([c.conv['precision']] if 'precision' in c.conv else []))
    return (c.file, t['id'], c.op, conv, c.dis, c.und, c.notes, sorted(c.kinds))


# ---------------------------------------------------------------- driver

def family_of(op):
    for head in ('matrix_to_euler', 'to_euler', 'from_euler'):
        if op.startswith(head + '_'):
            return head + '_<seq>'
    return op


def route_text(kinds):
    """How many tests had a component of each kind (one test may have several)."""
    parts = ['%s %d' % (k, kinds[k]) for k in ('rational', 'surd', 'mpmath', 'rule') if kinds.get(k)]
    if kinds.get('escalated'):
        parts.append('%d at %d/%d bits' % ((kinds['escalated'],) + PRECISIONS[1]))
    return ', '.join(parts)


def load(vdir, only):
    """The selected tests, and file-level disagreements (a wrong number_of_tests)."""
    tasks, issues = [], []
    files = sorted(f for f in os.listdir(vdir) if f.endswith('.json') and f != 'schema.json')
    if not files:
        raise OSError('no vector files in %s' % vdir)
    for f in files:
        with open(os.path.join(vdir, f)) as fh:
            d = json.load(fh)
        n = sum(len(g['tests']) for g in d['groups'])
        if d.get('number_of_tests') != n:
            issues.append((f, '-', '-', '-', 'number_of_tests', d.get('number_of_tests'), n))
        for g in d['groups']:
            op = g['operation']
            if only and not any(fnmatch.fnmatch(op, o) or o in (d['family'], family_of(op).replace('_<seq>', ''))
                                for o in only):
                continue
            for t in g['tests']:
                tasks.append((f, op, g['convention'], t))
    return tasks, issues


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    ap.add_argument('vectors_dir')
    ap.add_argument('--jobs', type=int, default=1)
    ap.add_argument('--only', nargs='+', default=[])
    ap.add_argument('--verbose', action='store_true')
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0
    start = time.time()
    try:
        tasks, issues = load(args.vectors_dir, args.only)
    except (OSError, ValueError, KeyError) as e:
        print('recheck_vectors: %s' % e, file=sys.stderr)
        return 2
    if not tasks:
        print('recheck_vectors: no test selected', file=sys.stderr)
        return 2
    # the slower tests first, so that the workers finish together
    tasks.sort(key=lambda x: 0 if 'euler' in x[1] or x[1] in ('from_matrix', 'slerp') else 1)
    if args.jobs > 1:
        with multiprocessing.Pool(args.jobs) as pool:
            results = list(pool.imap_unordered(check, tasks, chunksize=32))
    else:
        results = [check(x) for x in tasks]
    fam = defaultdict(lambda: {'n': 0, 'bad': 0, 'und': 0, 'kinds': Counter()})
    bad, und, notes, note_ids = list(issues), [], Counter(), defaultdict(list)
    for (f, tid, op, conv, dis, un, nt, kinds) in results:
        s = fam[family_of(op)]
        s['n'] += 1
        s['bad'] += bool(dis)
        s['und'] += bool(un) and not dis
        for k in kinds:
            s['kinds'][k] += 1
        for d in dis:
            bad.append((f, tid, op, conv) + d)
        if un and not dis:
            und.append((f, tid, op, conv, un))
        for n in nt:
            cls = re.sub(r':.*', '', n)
            notes[cls] += 1
            if len(note_ids[cls]) < 3 and tid not in note_ids[cls]:
                note_ids[cls].append(tid)
            if args.verbose:
                print('note: %s %s %s %s: %s' % (f, tid, op, conv, n))
    print('route: exact = gmpy2 rationals, surd = a + b sqrt(x) by integer square roots, '
          'mpmath = two evaluations at %d and %d bits (%d and %d where undecided) that must '
          'agree on every compared digit; per operation the tests having such components'
          % (PRECISIONS[0] + PRECISIONS[1]))
    print('%-22s %6s %6s %5s  %s' % ('operation', 'tests', 'disagr', 'undec', 'route'))
    for name in sorted(fam):
        s = fam[name]
        print('%-22s %6d %6d %5d  %s\n%36s[%s]' % (name, s['n'], s['bad'], s['und'],
                                                 ops.ROUTES.get(name, ''), '', route_text(s['kinds'])))
    ntests = len(results)
    nbad = sum(s['bad'] for s in fam.values())
    nund = len(und)
    errors = sum(1 for r in results if 'error' in r[7])
    bad.sort(key=lambda b: tuple(map(str, b[:4])))
    und.sort(key=lambda u: u[:4])
    print('\ncompared %d tests: %d disagree, %d undecided, %d agree (%.1f s, %d jobs)%s%s'
          % (ntests, nbad, nund, ntests - nbad - nund, time.time() - start, args.jobs,
             '; %d file-level disagreements' % len(issues) if issues else '',
             '; %d INTERNAL ERRORS (listed as undecided)' % errors if errors else ''))
    classes = Counter(re.sub(r'^alternative \d+: \w+\[\d+\] (.*)', r'alternatives (\1)',
                             re.sub(r'^\w+\[\d+\] ', '', b[4])) for b in bad)
    if bad:
        print('\ndisagreements by class: ' + ', '.join('%s %d' % kv for kv in sorted(classes.items())))
        print('\ndisagreements (file, id, operation, convention, field, stored, recomputed):')
        for b in bad:
            print('  %s %s %s %s | %s | stored %s | recomputed %s' % b)
    if und:
        why = Counter(u[1] for x in und for u in x[4])
        print('\nundecided (not failures): %d tests; reasons: %s'
              % (nund, '; '.join('%s (%d)' % kv for kv in why.most_common())))
        for x in und if args.verbose else und[:20]:
            print('  %s %s %s %s | %s' % (x[0], x[1], x[2], x[3], '; '.join('%s: %s' % u for u in x[4])))
    if notes:
        # 'scale floored': the stored scale is the format's smallest normal where the
        # scale itself is below it (as README's 'scale' says); 'signed zero': an expected
        # -0 for +0 or the reverse (every metric treats them alike)
        print('\nnotes (not failures): ' + ', '.join('%s %d (e.g. %s)' % (k, v, ' '.join(note_ids[k]))
                                                 for k, v in sorted(notes.items())))
    return 2 if errors else (1 if bad else 0)


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
