// quatref::fast — the compiled part: matrix to quaternion (projection onto
// the rotations, then Shepperd), and the version.
#include <quatref/fast/operations.hpp>

#include <cmath>

namespace quatref::fast {

namespace {

mat3 transpose(const mat3& a) {
    mat3 t;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[j][i];
    return t;
}

/// max |(M^T M - I)_ij|: how far M is from orthogonal.
double orthogonality_defect(const mat3& a) {
    double worst = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double e = i == j ? -1.0 : 0.0;
            for (int k = 0; k < 3; ++k) e += a.m[k][i] * a.m[k][j];
            worst = std::fmax(worst, std::fabs(e));
        }
    return worst;
}

/// (a^-1)^T by the adjugate: the cofactor matrix divided by det.
mat3 inverse_transpose(const mat3& a, double d) {
    const auto& m = a.m;
    mat3 c;
    c.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / d;
    c.m[0][1] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / d;
    c.m[0][2] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / d;
    c.m[1][0] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / d;
    c.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / d;
    c.m[1][2] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / d;
    c.m[2][0] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / d;
    c.m[2][1] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / d;
    c.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / d;
    return c;
}

/// The nearest rotation of m, refusing in the name of `op`.
mat3 nearest_rotation_as(const mat3& m_in, const char* op) {
    double big = 0;
    for (const auto& row : m_in.m)
        for (double e : row) {
            if (!std::isfinite(e)) detail::refuse(op, "matrix has a NaN or infinite entry");
            big = std::fmax(big, std::fabs(e));
        }
    if (big == 0) detail::refuse(op, "det = 0: a singular matrix has no nearest rotation");
    // The polar factor does not depend on a positive scale: a matrix of extreme
    // magnitude is scaled by a power of two (exact) so that the determinant
    // neither overflows nor underflows.
    const int k = (big > 0x1p300 || big < 0x1p-300) ? std::ilogb(big) : 0;  // rotations stay untouched
    mat3 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m.m[i][j] = std::ldexp(m_in.m[i][j], -k);
    const double d0 = detail::det(m);
    if (d0 < 0) detail::refuse(op, "det < 0: a reflection, not a rotation");
    if (d0 == 0) detail::refuse(op, "det = 0: a singular matrix has no nearest rotation");
    // A rounded rotation matrix is within a few u of orthogonal: nothing to do.
    if (orthogonality_defect(m) <= 0x1p-49) return m;
    // Newton's iteration for the orthogonal polar factor, X <- (g X + (g X)^-T / g) / 2,
    // with Higham's determinant scaling g = |det X|^(-1/3); quadratic once close.
    mat3 x = m;
    for (int it = 0; it < 60; ++it) {
        const double d = detail::det(x);
        const double g = 1 / std::cbrt(std::fabs(d));
        const mat3 c = inverse_transpose(x, d);
        mat3 next;
        double change = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                next.m[i][j] = (g * x.m[i][j] + c.m[i][j] / g) / 2;
                change = std::fmax(change, std::fabs(next.m[i][j] - x.m[i][j]));
            }
        x = next;
        if (change <= 0x1p-40) {  // one more step takes it to rounding level
            const mat3 c2 = inverse_transpose(x, detail::det(x));
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) x.m[i][j] = (x.m[i][j] + c2.m[i][j]) / 2;
            return x;
        }
    }
    return x;
}

/// Shepperd (eqs. 21-22, corrected) on the passive matrix A = R^T of the
/// nearest rotation: the largest of 4 q_i^2 = 1 + tr A, 1 - tr A + 2 A_ii as
/// pivot, the positive root.
quat shepperd_of_nearest(const mat3& m, const char* op) {
    const mat3 a = transpose(nearest_rotation_as(m, op));
    const auto& Q = a.m;
    const double tr = Q[0][0] + Q[1][1] + Q[2][2];
    const double d[4] = {1 + tr, 1 - tr + 2 * Q[0][0], 1 - tr + 2 * Q[1][1], 1 - tr + 2 * Q[2][2]};
    int p = 0;
    for (int i = 1; i < 4; ++i)
        if (d[i] > d[p]) p = i;
    const double qp = std::sqrt(d[p]) / 2, f = 4 * qp;
    const double f01 = Q[1][2] - Q[2][1], f02 = Q[2][0] - Q[0][2], f03 = Q[0][1] - Q[1][0];
    const double f23 = Q[1][2] + Q[2][1], f31 = Q[2][0] + Q[0][2], f12 = Q[0][1] + Q[1][0];
    quat q;
    switch (p) {
        case 0: q = {qp, f01 / f, f02 / f, f03 / f}; break;
        case 1: q = {f01 / f, qp, f12 / f, f31 / f}; break;
        case 2: q = {f02 / f, f12 / f, qp, f23 / f}; break;
        default: q = {f03 / f, f31 / f, f23 / f, qp}; break;
    }
    return detail::canonical(detail::unit(q, op));
}

}  // namespace

mat3 nearest_rotation(const mat3& m) { return nearest_rotation_as(m, "nearest_rotation"); }

namespace detail {
vec3 rotate_careful(const quat& q, const vec3& v) {
    const quat s = scaled(q, "rotate").s;
    require_finite(v, "rotate");
    const double m = std::fmax(std::fmax(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z));
    if (m == 0) return v;
    const int k = std::ilogb(m);
    const vec3 r = rotate_sandwich(s, {std::ldexp(v.x, -k), std::ldexp(v.y, -k), std::ldexp(v.z, -k)});
    return {std::ldexp(r.x, k), std::ldexp(r.y, k), std::ldexp(r.z, k)};
}
}  // namespace detail
/// Shepperd on m itself; the caller checks that the answer is unit.
quat shepperd_direct(const mat3& r) {
    // On the active matrix R = A^T: 4 q0 qi from R[k][j] - R[j][k], pairs from sums.
    const auto& Q = r.m;
    const double tr = Q[0][0] + Q[1][1] + Q[2][2];
    const double d[4] = {1 + tr, 1 - tr + 2 * Q[0][0], 1 - tr + 2 * Q[1][1], 1 - tr + 2 * Q[2][2]};
    int p = 0;
    for (int i = 1; i < 4; ++i)
        if (d[i] > d[p]) p = i;
    const double qp = std::sqrt(d[p]) / 2, f = 1 / (4 * qp);
    const double f01 = Q[2][1] - Q[1][2], f02 = Q[0][2] - Q[2][0], f03 = Q[1][0] - Q[0][1];
    const double f23 = Q[1][2] + Q[2][1], f31 = Q[2][0] + Q[0][2], f12 = Q[0][1] + Q[1][0];
    switch (p) {
        case 0: return {qp, f01 * f, f02 * f, f03 * f};
        case 1: return {f01 * f, qp, f12 * f, f31 * f};
        case 2: return {f02 * f, f12 * f, qp, f23 * f};
        default: return {f03 * f, f31 * f, f23 * f, qp};
    }
}

quat from_matrix(const mat3& m) {
    // Fast path: a proper matrix whose Shepperd answer is unit to 2^-45 is a rotation
    // to rounding (up to an error the NonOrthogonal budget allows); anything else —
    // non-finite, extreme scale, reflection, singular, visibly non-orthogonal — goes
    // through the projection, which also refuses what must be refused.
    const double d = detail::det(m);
    if (d >= 0.5 && d <= 2) {
        const quat q = shepperd_direct(m);
        const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
        if (std::fabs(n2 - 1) <= 0x1p-45) {
            // One reciprocal square root: ||q| - 1| grows by at most 2u, the
            // angle not at all (a positive scale), within the 16u rotation budget.
            const double r = 1 / std::sqrt(n2);
            return detail::canonical({q.w * r, q.x * r, q.y * r, q.z * r});
        }
    }
    return shepperd_of_nearest(m, "from_matrix");
}
quat from_matrix_passive(const mat3& a) { return shepperd_of_nearest(transpose(a), "from_matrix_passive"); }

const char* version() { return "quatref::fast 0.2.0 (single calls; batch kernels portable, avx2, avx512)"; }

}  // namespace quatref::fast
