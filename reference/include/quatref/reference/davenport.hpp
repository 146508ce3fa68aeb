// quatref reference — a second, independent route from a matrix to the
// quaternion of its nearest rotation (Davenport's q-method / Bar-Itzhack 2000):
// the q maximising tr(R(q)^T M) = q^T K q is the unit eigenvector of the
// largest eigenvalue of the symmetric 4x4 K. It shares nothing with
// Shepperd's method or the polar iteration, so their agreement is evidence
// for both (tests/reference_identities_test.cpp).
#pragma once

#include "rotation.hpp"

namespace quatref::ref {

/// K(M) with tr(R(q)^T M) = q^T K q for unit q (derivation in CONVENTIONS.md):
///   K = [[tr M, z^T], [z, M + M^T - tr(M) I]],
///   z = (M32 - M23, M13 - M31, M21 - M12)  (1-based).
template <class T>
mat4<T> davenport_matrix(const mat3<T>& M) {
    const auto& m = M.m;
    const T tr = trace(M);
    const T z[3] = {m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]};
    mat4<T> k;
    k.m[0][0] = tr;
    for (int i = 0; i < 3; ++i) {
        k.m[0][i + 1] = z[i];
        k.m[i + 1][0] = z[i];
        for (int j = 0; j < 3; ++j) k.m[i + 1][j + 1] = m[i][j] + m[j][i] - (i == j ? tr : T(0));
    }
    return k;
}

/// Cyclic Jacobi eigen-decomposition of a symmetric 4x4 matrix; returns the
/// unit eigenvector of the largest eigenvalue.
template <class T>
quat<T> dominant_eigenvector(mat4<T> a) {
    mat4<T> v;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) v.m[i][j] = T(i == j ? 1 : 0);
    const T eps = detail::epsilon_of<T>();
    for (int sweep = 0; sweep < 100; ++sweep) {
        T off(0), all(0);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                all += a.m[i][j] * a.m[i][j];
                if (i != j) off += a.m[i][j] * a.m[i][j];
            }
        if (off <= eps * eps * all) break;
        for (int p = 0; p < 3; ++p)
            for (int q = p + 1; q < 4; ++q) {
                if (a.m[p][q] == T(0)) continue;
                // Rotation that annihilates a[p][q] (Golub & Van Loan 8.5.2).
                const T theta = (a.m[q][q] - a.m[p][p]) / (T(2) * a.m[p][q]);
                const T t = (theta >= T(0) ? T(1) : T(-1)) /
                            (detail::abs_of(theta) + detail::sqrt_of(theta * theta + T(1)));
                const T c = T(1) / detail::sqrt_of(t * t + T(1)), s = t * c;
                for (int k = 0; k < 4; ++k) {  // a <- a J
                    const T akp = a.m[k][p], akq = a.m[k][q];
                    a.m[k][p] = c * akp - s * akq;
                    a.m[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 4; ++k) {  // a <- J^T a
                    const T apk = a.m[p][k], aqk = a.m[q][k];
                    a.m[p][k] = c * apk - s * aqk;
                    a.m[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 4; ++k) {  // v <- v J
                    const T vkp = v.m[k][p], vkq = v.m[k][q];
                    v.m[k][p] = c * vkp - s * vkq;
                    v.m[k][q] = s * vkp + c * vkq;
                }
            }
    }
    int best = 0;
    for (int i = 1; i < 4; ++i)
        if (a.m[i][i] > a.m[best][best]) best = i;
    return {v.m[0][best], v.m[1][best], v.m[2][best], v.m[3][best]};
}

/// Quaternion (canonical sign, unit) of the rotation nearest to the active matrix M.
template <class T>
quat<T> davenport_quaternion(const mat3<T>& M) {
    return detail::named("davenport_quaternion",
                         [&] { return canonical(normalize(dominant_eigenvector(davenport_matrix(M)))); });
}

}  // namespace quatref::ref
