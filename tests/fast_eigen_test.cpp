// quatref::fast <-> Eigen: the views alias our storage (no copy), the value
// conversions keep every component, and both libraries agree on conventions
// (Hamilton product, active rotation, R v = q v q^-1) where they overlap.
#include <quatref/fast/eigen.hpp>
#include <quatref/fast/operations.hpp>

#include <gtest/gtest.h>

namespace {

using namespace quatref::fast;

TEST(FastEigen, VectorAndMatrixViewsAliasTheStorage) {
    vec3 v{1, 2, 3};
    as_eigen(v) *= 2;  // writes through the view
    EXPECT_EQ(v.x, 2);
    EXPECT_EQ(v.z, 6);
    EXPECT_EQ(as_eigen(v).data(), &v.x);
    mat3 m{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}};
    EXPECT_EQ(as_eigen(m)(0, 1), 2);  // row-major: (row 0, column 1)
    EXPECT_EQ(as_eigen(m)(2, 0), 7);
    as_eigen(m)(1, 2) = -1;
    EXPECT_EQ(m.m[1][2], -1);
    vec3 many[2] = {{1, 2, 3}, {4, 5, 6}};
    EXPECT_EQ(as_eigen(many, 2)(1, 1), 5);  // column 1 is the second vector
}

TEST(FastEigen, QuaternionConversionKeepsComponentsDespiteStorageOrder) {
    const quat q{0.5, -0.5, 0.25, 0.75};
    const Eigen::Quaterniond e = to_eigen(q);
    EXPECT_EQ(e.w(), 0.5);
    EXPECT_EQ(e.x(), -0.5);
    EXPECT_EQ(e.coeffs()[3], 0.5);  // Eigen keeps w last in memory
    const quat back = from_eigen(e);
    EXPECT_EQ(back.w, q.w);
    EXPECT_EQ(back.z, q.z);
}

// Exact on small dyadic inputs: both compute the same products of exact numbers.
TEST(FastEigen, SameProductAndRotationConventionsAsEigen) {
    const quat i{0, 1, 0, 0}, j{0, 0, 1, 0};
    const quat k = from_eigen(to_eigen(i) * to_eigen(j));  // Eigen's operator* is Hamilton's
    const quat ours = product(i, j);
    EXPECT_EQ(ours.w, k.w);
    EXPECT_EQ(ours.z, k.z);
    EXPECT_EQ(ours.z, 1);
    // A quarter turn about z takes x to y in both (active rotation). Bounds, in
    // u = 2^-53 (first order): q = (c, 0, 0, s), c and s the C library's cos and
    // sin of h = fl(pi/2)/2 (|h - pi/4| < 0.3u) within 1 ulp = u each, so
    // |q|^2 = c^2 + s^2 is 1 within 2 (0.71 + 0.71) u = 2.9u, and 2cs = |q|^2
    // sin 2h' with h' = atan2(s, c) within 1.5u of pi/4: 2cs/|q|^2 = 1 - O(u^2).
    //  - rotate: t = q (.) [0, x] = (0, c, s, 0) exactly; y = (c/n2) s + c (s/n2),
    //    n2 = fl(c^2) + fl(s^2) rounded (2u relative), the divisions and products
    //    u each, the sum u: 5u relative of 2cs/|q|^2.
    //  - Eigen's v + w uv + q_v x uv: uv = (0, 2s, 0) exactly, y = fl(2 c s): 2cs
    //    within 2.9u of 1 (|q|^2), and the rounding u: 3.9u.
    const double u = 0x1p-53;
    const quat q = from_axis_angle({0, 0, 1}, 1.5707963267948966);
    const vec3 a = rotate(q, {1, 0, 0});
    const vec3 b = from_eigen(Eigen::Vector3d(to_eigen(q) * Eigen::Vector3d(1, 0, 0)));
    EXPECT_NEAR(a.y, 1, 5 * u);
    EXPECT_NEAR(b.y, 1, 3.9 * u);
    // to_matrix is Eigen's toRotationMatrix (active). Entry by entry (r = fl(1/n2),
    // within 2.9u + 2u + u of 1): the four zeros are exact in both; r22 = r n2
    // (d + 2 zz is n2's very sum) within 2u of 1, Eigen's 1 exactly; r00 = r11 = r d
    // with d = fl(c^2) - fl(s^2) (Sterbenz) within u of c^2 - s^2 = O(u), Eigen's
    // 1 - fl(2 s^2) within u of 1 - 2s^2 = c^2 - s^2 + (1 - |q|^2): u + 2.9u + u apart;
    // r01 = -r 2 fl(cs) (1 + u) and Eigen's -2 fl(cs) exactly (twz = fl(2s c) =
    // 2 fl(cs)): |r01 - e01| <= |r (1 + u) - 1| = 5.9u + u, and r10 alike. The
    // largest, 6.9u, bounds every entry.
    const mat3 r = to_matrix(q);
    const mat3 er = from_eigen(to_eigen(q).toRotationMatrix());
    for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y) EXPECT_NEAR(r.m[x][y], er.m[x][y], 6.9 * u) << x << "," << y;
}

}  // namespace
