// toyquat — a stand-in for *your* quaternion library: its own types (scalar
// last: x, y, z, w, as in ROS, Eigen's storage and Unity), plain double code,
// and only the four operations it needs. It knows nothing of quatref.
//
// The usual care, the one thing quatref's extreme-range vectors insist on:
// the norms are computed from the components scaled by a power of two
// (exact), so that no square overflows or underflows on the way.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace toyquat {

struct quat { double x, y, z, w; };
struct vec3 { double x, y, z; };
struct mat3 { double m[3][3]; };  // row-major

/// Hamilton product a b (i j = k).
inline quat mul(const quat& a, const quat& b) {
    return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
            a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

namespace detail {
inline bool finite(const quat& q) {
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}
/// The exponent e with max |c| in [2^e, 2^(e+1)), for finite c not all zero.
inline int exponent(double a, double b, double c, double d = 0) {
    return std::ilogb(std::max({std::fabs(a), std::fabs(b), std::fabs(c), std::fabs(d)}));
}
/// q / 2^e with its largest component in [1, 2): exact.
inline quat scaled(const quat& q, const char* op) {
    if (!finite(q)) throw std::domain_error(std::string(op) + ": non-finite quaternion");
    if (q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0) throw std::domain_error(std::string(op) + ": zero quaternion");
    const int e = exponent(q.x, q.y, q.z, q.w);
    return {std::ldexp(q.x, -e), std::ldexp(q.y, -e), std::ldexp(q.z, -e), std::ldexp(q.w, -e)};
}
}  // namespace detail

/// q / |q|; throws std::domain_error for zero or non-finite q.
inline quat normalized(const quat& q) {
    const quat s = detail::scaled(q, "normalized");
    const double n = std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z + s.w * s.w);
    return {s.x / n, s.y / n, s.z / n, s.w / n};
}

/// The rotation of q/|q| applied to v: v + w t + u x t with t = 2 u x v. v is
/// scaled like q, so that u x v neither overflows nor loses its digits to
/// underflow; the result is scaled back.
inline vec3 rotate(const quat& q, const vec3& v) {
    const quat n = normalized(q);
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw std::domain_error("rotate: non-finite vector");
    if (v.x == 0 && v.y == 0 && v.z == 0) return v;
    const int e = detail::exponent(v.x, v.y, v.z);
    const double x = std::ldexp(v.x, -e), y = std::ldexp(v.y, -e), z = std::ldexp(v.z, -e);
    const double tx = 2 * (n.y * z - n.z * y), ty = 2 * (n.z * x - n.x * z), tz = 2 * (n.x * y - n.y * x);
    return {std::ldexp(x + n.w * tx + (n.y * tz - n.z * ty), e), std::ldexp(y + n.w * ty + (n.z * tx - n.x * tz), e),
            std::ldexp(z + n.w * tz + (n.x * ty - n.y * tx), e)};
}

/// The rotation matrix of q/|q| (active: R v = rotate(q, v)).
inline mat3 to_matrix(const quat& q) {
    const quat n = normalized(q);
    const double xx = n.x * n.x, yy = n.y * n.y, zz = n.z * n.z;
    const double xy = n.x * n.y, xz = n.x * n.z, yz = n.y * n.z, wx = n.w * n.x, wy = n.w * n.y, wz = n.w * n.z;
    return {{{1 - 2 * (yy + zz), 2 * (xy - wz), 2 * (xz + wy)},
             {2 * (xy + wz), 1 - 2 * (xx + zz), 2 * (yz - wx)},
             {2 * (xz - wy), 2 * (yz + wx), 1 - 2 * (xx + yy)}}};
}

}  // namespace toyquat
