// The generators of generators.hpp. Doubles come from RapidCheck integers
// through our own mappings (never <random>, never RapidCheck's double
// generator): a run is reproducible from its RapidCheck seed on any compiler.
#include <quatref/properties/generators.hpp>

#include <quatref/reference.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace quatref::prop::gen {

namespace {

thread_local input_format g_format = input_format::binary64;
bool single() { return g_format == input_format::binary32; }
// g++ 12.2 at -O2 miscompiles {(double)(float)v.x, (double)(float)v.y, ...}:
// its SLP vectorizer keeps the narrowing of the last member only (a ten-line
// program shows it; clang, and g++ with -fno-tree-slp-vectorize, are right).
// The volatile keeps every rounding; tests/properties_binary32_test.cpp checks
// that every generator's output is a float.
double to_float(double x) {
    volatile float f = static_cast<float>(x);
    return f;
}

using W = ref::bin_real_t<60>;  // the exact-enough arithmetic for matrices made from quaternions

constexpr double two_pi = 6.283185307179586;  // the double nearest 2 pi: only spreads angles, never a constant of a result

/// Exponents in [lo, hi] ordered by distance from 0 (0, 1, -1, 2, -2, ...),
/// so that an index shrinking to 0 moves the exponent towards 0.
std::vector<int> exponents_by_size(int lo, int hi) {
    std::vector<int> r;
    const int far = std::max(std::abs(lo), std::abs(hi));
    for (int d = 0; d <= far; ++d) {
        if (d >= lo && d <= hi) r.push_back(d);
        if (d != 0 && -d >= lo && -d <= hi) r.push_back(-d);
    }
    return r;
}

rc::Gen<int> exponent(int lo, int hi) {
    lo = range_bound(lo), hi = range_bound(hi);
    auto order = std::make_shared<std::vector<int>>(exponents_by_size(lo, hi));
    return rc::gen::map(rc::gen::inRange<std::size_t>(0, order->size()), [order](std::size_t i) { return (*order)[i]; });
}

rc::Gen<int> choice(int n) { return rc::gen::inRange<int>(0, n); }

rc::Gen<double> signed_fraction() {  // (-1, 1), shrinks to 0
    return rc::gen::apply([](double f, int s) { return s ? -f : f; }, fraction(), choice(2));
}

/// Uniform direction on S^2 from two fractions; shrinks to (1, 0, 0).
rc::Gen<vec_in> direction() {
    return rc::gen::apply(
        [](double f1, double f2) {
            const double c = 1 - 2 * f1, r = std::sqrt(std::fmax(0.0, 1 - c * c)), phi = two_pi * f2;
            return to_input(vec_in{c, r * std::cos(phi), r * std::sin(phi)});
        },
        fraction(), fraction());
}

quat_in with_sign(quat_in q, int negative) { return negative ? quat_in{-q.w, -q.x, -q.y, -q.z} : q; }

template <class T>
ref::quat<T> lift(const quat_in& q) {
    return {T(q.w), T(q.x), T(q.y), T(q.z)};
}

/// m rounded to the current format. For binary32 through double: at most half
/// a float ulp plus 2^-54 per entry (|entries| <= 1), within the laws' input_u
/// per entry.
mat_in rounded(const ref::mat3<W>& m) {
    mat_in r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = static_cast<double>(m.m[i][j]);
    return to_input(r);
}

int largest_component(const quat_in& q) {
    const double a[4] = {std::fabs(q.w), std::fabs(q.x), std::fabs(q.y), std::fabs(q.z)};
    int k = 0;
    for (int i = 1; i < 4; ++i)
        if (a[i] > a[k]) k = i;
    return k;
}

}  // namespace

input_format current_format() { return g_format; }
drawing_in::drawing_in(input_format f) : saved_(g_format) { g_format = f; }
drawing_in::~drawing_in() { g_format = saved_; }

int range_bound(int b) { return single() && std::abs(b) >= 100 ? b / 8 : b; }
double input_u() { return single() ? 0x1p-24 : 0x1p-53; }
double to_input(double x) { return single() ? to_float(x) : x; }
quat_in to_input(const quat_in& q) {
    if (!single()) return q;
    return {to_float(q.w), to_float(q.x), to_float(q.y), to_float(q.z)};
}
vec_in to_input(const vec_in& v) {
    if (!single()) return v;
    return {to_float(v.x), to_float(v.y), to_float(v.z)};
}
mat_in to_input(const mat_in& m) {
    if (!single()) return m;
    mat_in r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = to_float(m.m[i][j]);
    return r;
}

rc::Gen<double> fraction() {
    const int bits = single() ? 24 : 53;
    return rc::gen::map(rc::gen::inRange<std::uint64_t>(0, std::uint64_t{1} << bits),
                        [bits](std::uint64_t k) { return std::ldexp(static_cast<double>(k), -bits); });
}

rc::Gen<double> power_of_two(int lo, int hi) {
    return rc::gen::map(exponent(lo, hi), [](int e) { return std::ldexp(1.0, e); });
}

rc::Gen<quat_in> uniform_unit_quaternion() {
    return rc::gen::apply(
        [](double u1, double u2, double u3, int negative) {
            const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
            const double t1 = two_pi * u2, t2 = two_pi * u3;
            return to_input(with_sign({a * std::cos(t1), a * std::sin(t1), b * std::sin(t2), b * std::cos(t2)}, negative));
        },
        fraction(), fraction(), fraction(), choice(2));
}

rc::Gen<quat_in> rotation() {
    return rc::gen::mapcat(choice(5), [](int kind) -> rc::Gen<quat_in> {
        if (kind == 0) return uniform_unit_quaternion();
        return rc::gen::apply(
            [kind](vec_in n, int k, double f, int negative) {
                const double d = std::ldexp(1 + f, -k);  // 2^-k (1 + f)
                double w = 0, s = 1;                      // kind 4: exactly pi
                if (kind == 1) w = 1, s = 0;              // exactly 0
                if (kind == 2) w = std::cos(d / 2), s = std::sin(d / 2);  // angle d
                if (kind == 3) w = std::sin(d / 2), s = std::cos(d / 2);  // angle pi - d
                return to_input(with_sign({w, s * n.x, s * n.y, s * n.z}, negative));
            },
            direction(), rc::gen::inRange(1, 61), fraction(), choice(2));
    });
}

rc::Gen<quat_in> quaternion(int lo, int hi, int spread) {
    return rc::gen::apply(
        [](quat_in q, int e, int mode, int s0, int s1, int s2, int s3, int zeros) {
            double c[4] = {q.w, q.x, q.y, q.z};
            const int s[4] = {s0, s1, s2, s3};
            for (int i = 0; i < 4; ++i) {
                if (mode == 1) c[i] = std::ldexp(c[i], -s[i]);
                if (mode == 2 && (zeros >> i & 1)) c[i] = 0;
            }
            if (c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0) c[0] = 1;
            // Scale (exactly, by a power of two) so that the largest component is in
            // [2^e, 2^(e+1)): |q| in [2^e, 2^(e+2)) whatever was zeroed or spread, the
            // bound the laws' partial-scale (underflow) arguments rest on.
            const double m = std::fmax(std::fmax(std::fabs(c[0]), std::fabs(c[1])), std::fmax(std::fabs(c[2]), std::fabs(c[3])));
            const int k = e - std::ilogb(m);
            for (double& x : c) x = std::ldexp(x, k);
            // (q is already in the format; a spread component scaled below float's
            // normal range is rounded again: the largest stays exact.)
            return to_input(quat_in{c[0], c[1], c[2], c[3]});
        },
        rotation(), exponent(lo, hi), choice(3), rc::gen::inRange(0, spread + 1), rc::gen::inRange(0, spread + 1),
        rc::gen::inRange(0, spread + 1), rc::gen::inRange(0, spread + 1), rc::gen::inRange(1, 15));
}

rc::Gen<quat_in> near_unit_quaternion() {
    return rc::gen::apply(
        [](quat_in q, double f, int k, int negative) {
            const double l = 1 + (negative ? -f : f) * std::ldexp(1.0, -k);
            return to_input(quat_in{l * q.w, l * q.x, l * q.y, l * q.z});
        },
        rotation(), fraction(), rc::gen::inRange(1, 61), choice(2));
}

rc::Gen<vec_in> vector(int lo, int hi) {
    return rc::gen::apply(
        [](vec_in d, double f, int e, int mode, int zeros) {
            const double m = std::ldexp(1 + f, e);
            vec_in v{d.x * m, d.y * m, d.z * m};
            if (mode == 7) {  // one or two exact zeros
                if (zeros & 1) v.x = 0;
                if (zeros & 2) v.y = 0;
                if (zeros & 4) v.z = 0;
                if (v.x == 0 && v.y == 0 && v.z == 0) v.x = m;
            }
            return to_input(v);
        },
        direction(), fraction(), exponent(lo, hi), choice(8), rc::gen::inRange(1, 7));
}

rc::Gen<matrix_case> shepperd_boundary_matrix() {
    return rc::gen::apply(
        [](int pair, double fa, int k_index, double fb, double fc, int signs) {
            static const int pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
            static const int ulps[7] = {0, 1, -1, 2, -2, 3, -3};
            const int i = pairs[pair][0], j = pairs[pair][1];
            const double a = to_input(0.5 + fa / 2);  // the tied magnitude, in [0.5, 1]
            double b = a;  // k ulps of the format away
            for (int n = 0; n < std::abs(ulps[k_index]); ++n)
                b = single() ? to_float(std::nextafter(static_cast<float>(b), ulps[k_index] > 0 ? 2.0f : 0.0f))
                             : std::nextafter(b, ulps[k_index] > 0 ? 2.0 : 0.0);
            double c[4];
            int rest = 0;
            for (int m = 0; m < 4; ++m) {
                if (m == i) c[m] = a;
                else if (m == j) c[m] = b;
                else c[m] = to_input(a * (rest++ == 0 ? fb : fc));  // smaller than the pair
                if (signs >> m & 1) c[m] = -c[m];
            }
            matrix_case r;
            r.q = {c[0], c[1], c[2], c[3]};
            r.m = rounded(ref::active_matrix(ref::normalize(lift<W>(r.q))));
            r.branch = i;
            return r;
        },
        choice(6), fraction(), choice(7), fraction(), fraction(), choice(16));
}

rc::Gen<perturbed_matrix_case> perturbed_matrix() {
    const auto base = rc::gen::mapcat(choice(2), [](int kind) -> rc::Gen<quat_in> {
        if (kind == 0) return uniform_unit_quaternion();
        return rc::gen::map(shepperd_boundary_matrix(), [](const matrix_case& c) { return c.q; });
    });
    const auto entries = rc::gen::container<std::vector<double>>(9, signed_fraction());
    return rc::gen::apply(
        [](quat_in q, std::vector<double> e, int k_from_52) {
            // k in [6, 52] (binary32: [6, 23]); shrinks to the smallest perturbation, 2^-52 (2^-23).
            const int top = single() ? 23 : 52;
            const int k = top - std::min(k_from_52, top - 6);
            ref::mat3<W> m = ref::active_matrix(ref::normalize(lift<W>(q)));
            W f(0);
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) {
                    const W d = ldexp(W(e[static_cast<std::size_t>(3 * r + c)]), -k);
                    m.m[r][c] += d;
                    f += d * d;
                }
            perturbed_matrix_case out;
            out.q = q;
            out.m = rounded(m);
            // ||eps E||_F of the exact perturbation, plus the rounding of m (half an ulp <= input_u per entry,
            // entries below 2, nine entries: 3 input_u; bounded by 3 * 2 input_u, which also covers
            // binary32's rounding through double): a bound on ||fl(R + eps E) - R||_F.
            out.perturbation = std::nextafter(static_cast<double>(sqrt(f)) + 3 * 2 * input_u(), 1.0);
            out.branch = largest_component(q);
            return out;
        },
        base, entries, rc::gen::inRange(0, (single() ? 23 : 52) - 5));
}

rc::Gen<vec_in> angular_rate(int lo, int hi) {
    return rc::gen::mapcat(choice(8), [lo, hi](int mode) -> rc::Gen<vec_in> {
        if (mode == 0) return rc::gen::just(vec_in{0, 0, 0});
        return rc::gen::apply(
            [](vec_in d, double f, int e) {
                const double m = std::ldexp(1 + f, e);
                return to_input(vec_in{d.x * m, d.y * m, d.z * m});
            },
            direction(), fraction(), exponent(lo, hi));
    });
}

rc::Gen<double> time_step(int kmax) {
    return rc::gen::mapcat(choice(8), [kmax](int mode) -> rc::Gen<double> {
        if (mode == 0) return rc::gen::just(0.0);
        return rc::gen::apply([](double f, int k) { return to_input(std::ldexp(1 + f, -k)); }, fraction(), rc::gen::inRange(0, kmax + 1));
    });
}

void showValue(const matrix_case& c, std::ostream& os) {
    os << "matrix ";
    showValue(c.m, os);
    os << " rounded from R(q/|q|), q = ";
    showValue(c.q, os);
    os << " (tied pair starts at component " << c.branch << ")";
}

void showValue(const perturbed_matrix_case& c, std::ostream& os) {
    os << "matrix ";
    showValue(c.m, os);
    os << " = fl(R(q/|q|) + eps E), q = ";
    showValue(c.q, os);
    os << ", ||M - R||_F <= " << hex_and_decimal(c.perturbation) << " (largest pivot " << c.branch << ")";
}

}  // namespace quatref::prop::gen
