// quatref reference — the rotation between two directions, CONVENTIONS.md
// section 15: from_two_vectors(a, b) is the unit quaternion of the
// shortest-arc rotation taking the direction of a to the direction of b,
// R(q) a/|a| = b/|b| (Hamilton product, active rotation, scalar first).
//
// Derivation (section 15 has it in full). For unit a, b at angle theta in
// [0, pi], c = a.b = cos theta, |a x b| = sin theta, the shortest arc turns by
// theta about n = a x b / |a x b|, so by eq. 14 q = [cos(theta/2), sin(theta/2) n].
// With 1 + cos theta = 2 cos^2(theta/2) and sin theta = 2 sin(theta/2) cos(theta/2),
//     [1 + a.b, a x b] = 2 cos(theta/2) [cos(theta/2), sin(theta/2) n],
// so q is [1 + a.b, a x b] normalised (theta < pi). For any non-zero a, b the
// same holds for X = [|a||b| + a.b, a x b] (the unit case times |a||b| > 0).
// Near antiparallel |a||b| + a.b cancels; Lagrange's identity |a|^2 |b|^2 =
// (a.b)^2 + |a x b|^2 gives the same number as |a x b|^2 / (|a||b| - a.b),
// whose denominator lies in [|a||b|, 2 |a||b|] when a.b < 0. Each branch is
// taken where it has no cancellation, so the only subtraction left is inside
// a x b, computed on the inputs as given (no normalisation first): for double
// inputs at 106 bits or more its products are exact and each component is one
// rounding of an exact difference. a x b = 0 (decided in T's arithmetic, so
// exactly for rational inputs and for double inputs at >= 106 bits): a.b > 0
// gives the identity, a.b < 0 the half turn about a x e_k, e_k the basis
// vector of a's component of smallest magnitude (first of ties), with the
// canonical sign. Every result has w >= 0 (w > 0 except for that half turn).
//
// Invalid input: a NaN or infinity (kind non_finite), a zero a or b (kind
// zero_axis, as from_axis_angle's zero axis: a direction that is not there).
//
// Error bounds, in the rotation metric (vectors/README.md: the angle between
// the rotations and | |q| - 1 |), first order in the unit u of T (standard
// model, every + - * / sqrt correctly rounded). Notation: N = |a||b|,
// D = a.b, v = a x b, theta the angle between a and b, sigma = cos(theta/2)
// = sin(phi/2) with phi the angle between -a and b; |X| = 2 N sigma, and
// tan psi = W/|v| with 2 psi = pi - theta places X in its (w, |v|) plane
// (sin psi = sigma, cos psi = sin(theta/2)). The 4-D angle between the
// computed X~ and X is at most sqrt((r sin(theta)/2)^2 + (sin(theta/2) beta)^2)
// + |delta|/|X|: r the relative error of W/|v| (d psi = r sin(2 psi)/2),
// beta the angle between the relatively perturbed v and v, delta an absolute
// error of v~ (its effect through |v|^2 on W included: the part of (dW,
// delta) perpendicular to X is sigma delta_par in the plane and delta_perp
// out of it). normalize() adds u to that angle (one division per component)
// and leaves | |q| - 1 | <= 4u (gamma_4, the root, the division); the
// rotation angle is twice the 4-D angle.
//  (i) Products a_i b_j exact in T (double inputs at >= 106 bits): v_i one
//      rounding (beta <= u, |v| within u, delta = 0); |a|^2, |b|^2 within 2u,
//      N within 3.5u; D within 2u N. D >= 0: W within 6.5u, r <= 7.5u, angle
//      <= sqrt(3.75^2 + 1/2) u + u at theta = pi/2: rotation <= 9.7u. D < 0:
//      |v|^2 3u, N - D within 5.5u + u, the division u: r <= 11.5u; the
//      maximum of 5.75^2 sin^2 theta + sin^2(theta/2) over [pi/2, pi] is 33.56
//      (theta just above pi/2): rotation <= 2 (5.79 + 1) u = 13.6u. At any
//      angle, 13.6u: no growth near antiparallel.
// (ii) General inputs (the reference at double): each product rounded, so
//      v~ = (I + E) v + delta with |E_ii| <= u and |delta| <= u (sum over the
//      components of (|a_j b_k| + |a_k b_j|)^2)^(1/2) <= sqrt2 u N; N within
//      4.5u, D within 3u N. D >= 0: r <= 9.5u, angle <= 4.80u + u; D < 0:
//      r <= 13.5u, angle <= 6.79u + u; delta adds sqrt2 u N / (2 N sigma).
//      Rotation <= 15.6u + 1.42u / sin(phi/2) to first order: the term the
//      problem's conditioning (1 / sin(phi/2), CONVENTIONS.md section 15) makes
//      of a backward error sqrt2 u / 2 in the directions. Where that term is
//      not small the first order does not hold, but the angle between X and
//      X + E is at most arcsin(|E| / |X|), and 2 arcsin(x) <= pi x: with
//      1.42 raised to pi/sqrt2 = 2.22 (2.25) the bound holds at every angle
//      (the case split: for |delta|/|X| >= 14.3u, 2 arcsin of the sum is at
//      most 2.09 |delta|/|X| + 31.2u up to 1/2 and pi times it beyond, both
//      below 15.6u + 3.18 |delta|/|X|; below, first order). At sin(phi/2) <=
//      0.71u the rounded products may even give a x b = 0 and the rule's half
//      turn, an error up to pi rad, which 2.25u / sin(phi/2) >= pi covers.
//      So 15.6u + 2.25u / sin(phi/2) at every angle: the budget.
// The half turn: n's components are copies of a's (exact), so only
// normalize() rounds: 2u in angle, 4u in norm.
#pragma once

#include "rotation.hpp"

namespace quatref::ref {

namespace detail {

template <class T>
bool is_zero(const vec3<T>& v) {
    return v.x == T(0) && v.y == T(0) && v.z == T(0);
}

template <class T>
void require_direction(const vec3<T>& v, const char* op, const char* name) {
    require_finite(v, op);
    if (is_zero(v))
        throw invalid_input(invalid_input::kind::zero_axis,
                            std::string(op) + ": " + name + " is the zero vector (it has no direction)");
}

/// a x e_k, e_k the basis vector of a's component of smallest magnitude (the
/// first of ties: x, then y, then z): the axis of the half turn that takes a
/// to -a (CONVENTIONS.md section 15). Not small: |a x e_k|^2 = |a|^2 - a_k^2
/// >= 2/3 |a|^2, since a_k^2 is the smallest of three squares.
template <class T>
vec3<T> half_turn_axis(const vec3<T>& a) {
    const T x = abs_of(a.x), y = abs_of(a.y), z = abs_of(a.z);
    if (x <= y && x <= z) return {T(0), a.z, -a.y};  // a x e_x
    if (y <= z) return {-a.z, T(0), a.x};            // a x e_y
    return {a.y, -a.x, T(0)};                        // a x e_z
}

/// The shortest arc unnormalised: X = [|a||b| + a.b, a x b] (the scalar part
/// by Lagrange's identity when a.b < 0); the identity [1, 0] for a x b = 0,
/// a.b > 0; [0, half_turn_axis(a)] for a x b = 0, a.b < 0. Finite non-zero
/// a, b (the caller checks). X is rational for rational a, b with rational
/// |a||b|, so section 15's identities can be checked exactly on it.
template <class T>
quat<T> shortest_arc(const vec3<T>& a, const vec3<T>& b) {
    const vec3<T> v = cross(a, b);
    const T d = dot(a, b);
    if (is_zero(v)) {
        // |a|^2 |b|^2 = d^2 + |v|^2 > 0, so d != 0 here.
        if (d > T(0)) return quat<T>::identity();
        return quat<T>::pure(half_turn_axis(a));
    }
    const T n = sqrt_of(dot(a, a) * dot(b, b));  // |a||b|
    const T w = d >= T(0) ? n + d : dot(v, v) / (n - d);
    return quat<T>::from_parts(w, v);
}

}  // namespace detail

/// The unit quaternion of the shortest-arc rotation taking the direction of a
/// to the direction of b (CONVENTIONS.md section 15): R(q) a/|a| = b/|b|, the
/// rotation angle equal to the angle between a and b, w >= 0 (canonical).
/// Parallel: the identity. Antiparallel: the half turn about
/// a x e_k / |a x e_k| (e_k: a's component of smallest magnitude, the first
/// of ties), canonical sign. Zero or non-finite a or b: invalid_input.
template <class T>
quat<T> from_two_vectors(const vec3<T>& a, const vec3<T>& b) {
    detail::require_direction(a, "from_two_vectors", "a");
    detail::require_direction(b, "from_two_vectors", "b");
    // X has w > 0, or w = 0 and the half turn's axis, whose sign canonical() fixes.
    return canonical(normalize(detail::shortest_arc(a, b)));
}

}  // namespace quatref::ref
