// quatref reference — the error quaternion, section 3.6.
#pragma once

#include "rotation.hpp"

namespace quatref::ref {

/// delta q = q (x) q~^-1 = |q~|^-2 q (x) q~*, eq. 23, with the Shuster product
/// (x) of eq. 6, as the document (after Markley-Crassidis) defines it. In the
/// Hamilton convention this is q~^-1 (.) q: the rotation that takes the desired
/// attitude q~ to the current one q. It is the identity exactly when q and q~
/// are the same rotation up to scale and sign (for unit inputs: q~ = +-q).
/// A zero q~ is invalid_input (it has no inverse, eq. 9).
template <class T>
quat<T> error_quaternion(const quat<T>& q, const quat<T>& q_desired) {
    detail::require_finite(q, "error_quaternion");
    return detail::named("error_quaternion", [&] { return shuster(q, inverse(q_desired)); });
}

}  // namespace quatref::ref
