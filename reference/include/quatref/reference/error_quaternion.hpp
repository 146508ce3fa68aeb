// quatref reference — the error quaternion, section 3.6 (CONVENTIONS.md section 8).
#pragma once

#include "conventions.hpp"

namespace quatref::ref {

/// The error quaternion of a convention whose product is `r`: eq. 23,
/// delta q = q * q~^-1 = |q~|^-2 q * q~*, read with that convention's own
/// product * (one definition per convention, used by the vectors, the
/// properties and quatref::fast alike):
///  - Shuster (eq. 6, the document's reading after Markley-Crassidis):
///    q (x) q~^-1 = q~^-1 (.) q, so q = q~ (.) dq: the error in the body frame;
///  - Hamilton (eq. 5): q (.) q~^-1, so q = dq (.) q~: the error in the
///    reference frame (what quatref::fast and a Hamilton subject compute).
/// Either is the identity exactly when q and q~ are the same rotation up to
/// scale and sign, and turns by angle_between(q~, q). The two are related
/// exactly by conjugation: q (x) q~^-1 = conj(q* (.) (q~*)^-1), the rewrite
/// the checker derives Shuster tests with (catalogue.hpp, rewrite).
/// A zero q~ is invalid_input (it has no inverse, eq. 9); so is a non-finite q.
template <class T>
quat<T> error_quaternion(product_rule r, const quat<T>& q, const quat<T>& q_desired) {
    detail::require_finite(q, "error_quaternion");
    return detail::named("error_quaternion", [&] { return product(r, q, inverse(q_desired)); });
}

}  // namespace quatref::ref
