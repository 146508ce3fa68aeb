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
    // A quarter turn about z takes x to y in both (active rotation). 4u bound:
    // the two libraries round cos(pi/4) products differently.
    const quat q = from_axis_angle({0, 0, 1}, 1.5707963267948966);
    const vec3 a = rotate(q, {1, 0, 0});
    const vec3 b = from_eigen(Eigen::Vector3d(to_eigen(q) * Eigen::Vector3d(1, 0, 0)));
    EXPECT_NEAR(a.y, 1, 4 * 0x1p-53);
    EXPECT_NEAR(b.y, 1, 4 * 0x1p-53);
    // to_matrix is Eigen's toRotationMatrix (active), to 4u per entry.
    const mat3 r = to_matrix(q);
    const mat3 er = from_eigen(to_eigen(q).toRotationMatrix());
    for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y) EXPECT_NEAR(r.m[x][y], er.m[x][y], 4 * 0x1p-53) << x << "," << y;
}

}  // namespace
