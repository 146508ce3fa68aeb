// quatref reference — rotation matrix -> quaternion, section 3.5.
#pragma once

#include "rotation.hpp"

namespace quatref::ref {

/// Which of eq. 21's four expressions Shepperd's method took as its pivot.
enum class shepperd_branch { q0 = 0, q1 = 1, q2 = 2, q3 = 3 };

template <class T>
struct shepperd_result {
    quat<T> q;               ///< as computed: pivot component positive, not normalised
    shepperd_branch branch;  ///< the largest of the four 4 q_i^2 of eq. 21
};

/// Shepperd's method on the passive (attitude) matrix A = passive_matrix(q),
/// eqs. 21-22 as corrected in ERRATA.md (E6, E7). Exactly the published
/// algorithm, applied to any finite matrix: the four 4 q_i^2 of eq. 21, the
/// largest (first index on ties) as pivot with the positive root, the other
/// three components from the three eq. 22 relations that contain the pivot.
/// For a non-orthogonal input the result is neither unit nor the nearest
/// rotation; use quaternion_from_passive_matrix for that.
template <class T>
shepperd_result<T> shepperd_passive(const mat3<T>& A) {
    if (!all_finite(A))
        throw invalid_input(invalid_input::kind::non_finite, "shepperd_passive: matrix has a NaN or infinite entry");
    const auto& Q = A.m;  // Q[r-1][c-1] is the document's Q_rc
    const T tr = trace(A);
    const T d[4] = {T(1) + tr,                           // 4 q0^2, eq. 21
                    T(1) - tr + T(2) * Q[0][0],          // 4 q1^2
                    T(1) - tr + T(2) * Q[1][1],          // 4 q2^2
                    T(1) - tr + T(2) * Q[2][2]};         // 4 q3^2 (E6)
    std::size_t p = 0;
    for (std::size_t i = 1; i < 4; ++i)
        if (d[i] > d[p]) p = i;
    // The six products of eq. 22 (E7: the last three are sums, not differences).
    const T f01 = Q[1][2] - Q[2][1];  // 4 q0 q1
    const T f02 = Q[2][0] - Q[0][2];  // 4 q0 q2
    const T f03 = Q[0][1] - Q[1][0];  // 4 q0 q3
    const T f23 = Q[1][2] + Q[2][1];  // 4 q2 q3
    const T f31 = Q[2][0] + Q[0][2];  // 4 q3 q1
    const T f12 = Q[0][1] + Q[1][0];  // 4 q1 q2
    const T qp = detail::sqrt_of(d[p]) / T(2);
    const T four_qp = T(4) * qp;
    quat<T> q;
    switch (p) {
        case 0: q = {qp, f01 / four_qp, f02 / four_qp, f03 / four_qp}; break;
        case 1: q = {f01 / four_qp, qp, f12 / four_qp, f31 / four_qp}; break;
        case 2: q = {f02 / four_qp, f12 / four_qp, qp, f23 / four_qp}; break;
        default: q = {f03 / four_qp, f31 / four_qp, f23 / four_qp, qp}; break;
    }
    return {q, static_cast<shepperd_branch>(p)};
}

/// Shepperd's method for the active matrix R = active_matrix(q) = A^T.
template <class T>
shepperd_result<T> shepperd_active(const mat3<T>& R) {
    return detail::named("shepperd_active", [&] { return shepperd_passive(transpose(R)); });
}

/// True when M^T M = I and det M = +1 exactly (no tolerance).
template <class T>
bool is_exact_rotation(const mat3<T>& M) {
    return transpose(M) * M == identity3<T>() && determinant(M) == T(1);
}

/// The rotation matrix nearest to M in the Frobenius norm: the orthogonal
/// polar factor, by Newton's iteration X <- (g X + (g X)^-T) / 2 with
/// Higham's determinant scaling g = |det X|^(-1/3) (quadratically convergent).
/// det M < 0 (a reflection; its nearest orthogonal matrix is not a rotation)
/// and det M = 0 (no unique nearest rotation) are invalid_input.
template <class T>
mat3<T> nearest_rotation(const mat3<T>& M) {
    if (!all_finite(M))
        throw invalid_input(invalid_input::kind::non_finite, "nearest_rotation: matrix has a NaN or infinite entry");
    const T det = determinant(M);
    if (det < T(0))
        throw invalid_input(invalid_input::kind::reflection, "nearest_rotation: det < 0, the matrix is a reflection");
    if (det == T(0))
        throw invalid_input(invalid_input::kind::singular_matrix, "nearest_rotation: det = 0, the matrix is singular");
    if (is_exact_rotation(M)) return M;
    using std::cbrt;
    const T eps = detail::epsilon_of<T>();
    mat3<T> X = M;
    for (int it = 0; it < 200; ++it) {
        const T g = T(1) / cbrt(detail::abs_of(determinant(X)));
        const mat3<T> gX = g * X;
        const mat3<T> next = (T(1) / T(2)) * (gX + transpose(inverse(gX)));
        const T change = frobenius_squared(next - X);
        X = next;
        // Quadratic convergence: once a step changes X by less than sqrt(eps),
        // the next step is at the working precision.
        if (change <= eps) {
            const mat3<T> last = (T(1) / T(2)) * (X + transpose(inverse(X)));
            return last;
        }
    }
    throw invalid_input(invalid_input::kind::no_convergence, "nearest_rotation: polar iteration did not converge");
}

/// The unit quaternion, canonical sign (rotation.hpp), of the rotation
/// nearest to the active matrix M: Shepperd's method on nearest_rotation(M),
/// normalised. For an exactly orthogonal M this is Shepperd alone.
template <class T>
quat<T> quaternion_from_active_matrix(const mat3<T>& M) {
    return detail::named("quaternion_from_active_matrix",
                         [&] { return canonical(normalize(shepperd_active(nearest_rotation(M)).q)); });
}

/// As quaternion_from_active_matrix, for the passive matrix A = M.
template <class T>
quat<T> quaternion_from_passive_matrix(const mat3<T>& A) {
    return detail::named("quaternion_from_passive_matrix",
                         [&] { return canonical(normalize(shepperd_active(nearest_rotation(transpose(A))).q)); });
}

}  // namespace quatref::ref
