// quatref properties — generators for numerics (RapidCheck's own floating-point
// generators have no tiny, huge or subnormal values and integer-only ranges).
//
// Every double is made from RapidCheck integers by our own mapping, so it
// shrinks with them: fractions towards 0, exponents towards 0, choices towards
// the first (simplest) alternative. A failing unit quaternion shrinks towards
// the identity, an angle towards 0 (or pi - 0), a magnitude towards 1, a
// perturbation towards the smallest one tried.
#pragma once

#include "inputs.hpp"

#include <rapidcheck.h>

namespace quatref::prop::gen {

// ---- the format the inputs are drawn in ---------------------------------------------
//
// The laws are stated for binary64 inputs. For a binary32 implementation
// (a subject that declares binary32) the generators draw binary32 inputs
// instead, on the thread that runs the laws (run_laws sets it from the
// subject's convention): every generated value is a float (fractions in steps
// of 2^-24, every output rounded to float once), and the laws' range bounds
// |b| >= 100 — chosen to keep every partial result's scale within
// [2^-900, 2^900] in binary64 — become b / 8 (truncated), which keeps it
// within [2^-112.5, 2^112.5], inside float's normal range [2^-126, 2^128)
// as [2^-900, 2^900] is inside double's. Smaller bounds (angles 2^-60, rates,
// time steps, exponents of -30 ... 4) are about accuracy, not range, and stay.

enum class input_format { binary64, binary32 };
/// The current thread's format (binary64 unless a drawing_in is alive).
input_format current_format();
/// Draws in `f` on this thread while alive.
class drawing_in {
public:
    explicit drawing_in(input_format f);
    ~drawing_in();
    drawing_in(const drawing_in&) = delete;
    drawing_in& operator=(const drawing_in&) = delete;

private:
    input_format saved_;
};
/// A law's range bound in the current format (see above): b, or b / 8 for
/// |b| >= 100 in binary32.
int range_bound(int b);
/// The unit roundoff of the current format, 2^-53 or 2^-24: the rounding of an
/// input a law builds itself (the "2^-53" terms of the laws' tolerances).
double input_u();
/// x rounded to the current format (identity in binary64): inputs a law
/// computes itself must be rounded before the law reads them as exact.
double to_input(double x);
quat_in to_input(const quat_in& q);
vec_in to_input(const vec_in& v);
mat_in to_input(const mat_in& m);

/// [0, 1) in steps of 2^-53 (k 2^-53, k uniform; shrinks to 0); 2^-24 in binary32.
rc::Gen<double> fraction();
/// 2^e, e uniform in [lo, hi] (shrinks towards e = 0, or the end nearer to it).
/// In every generator, lo and hi are range bounds (range_bound).
rc::Gen<double> power_of_two(int lo, int hi);

/// Uniform on S^3 (Shoemake's subgroup algorithm), either sign; shrinks to the identity.
rc::Gen<quat_in> uniform_unit_quaternion();
/// A unit quaternion whose rotation angle is targeted: one of uniform, exactly
/// 0, 2^-k (1 + f) for k in [1, 60], pi - 2^-k (1 + f) and exactly pi
/// (w = 0), about a uniform axis, either sign. Components are computed so that
/// no cancellation happens near pi (w = sin(d/2) for the angle pi - d).
rc::Gen<quat_in> rotation();
/// A non-unit quaternion: a rotation() direction, with probability 1/3 each
/// component further scaled by its own 2^-s (s in [0, spread]: components up
/// to 2^spread apart) or set to zero, then scaled exactly so that its largest
/// component is in [2^e, 2^(e+1)), e in [lo, hi]: |q| in [2^e, 2^(e+2)).
/// Never the zero quaternion. (Subnormal components are the vectors' job.)
rc::Gen<quat_in> quaternion(int lo, int hi, int spread);
/// A quaternion near the unit sphere: a rotation() times 1 +- f 2^-k, k in
/// [1, 60] (the scale rounded into the components: not a power of two), where
/// "already unit, skip the work" shortcuts go wrong.
rc::Gen<quat_in> near_unit_quaternion();
/// A vector: uniform direction on S^2 times (1 + f) 2^e, e in [lo, hi]; with
/// probability 1/8 one or two components are exactly zero.
rc::Gen<vec_in> vector(int lo, int hi);

/// A rotation matrix R(q) at a boundary of Shepperd's pivot choice: two of
/// |w|, |x|, |y|, |z| tied as the largest, or k ulps apart (|k| <= 3), the
/// others smaller; R(q/|q|) computed at 200 bits and rounded once. `branch`
/// is the index (0 = w) of the tied pair's first member.
struct matrix_case {
    mat_in m;
    quat_in q;   ///< the quaternion m was rounded from (m = fl(R(q/|q|)))
    int branch = 0;
};
void showValue(const matrix_case& c, std::ostream& os);
rc::Gen<matrix_case> shepperd_boundary_matrix();
/// A rotation (uniform, or at a Shepperd boundary) plus eps E with E's entries
/// in [-1, 1) and eps = 2^-k, k in [6, 52]; `perturbation` >= ||eps E||_F
/// (computed at 200 bits, rounded up). The largest pivot of the quaternion
/// (0 = w) is `branch`.
struct perturbed_matrix_case {
    mat_in m;
    quat_in q;
    double perturbation = 0;
    int branch = 0;
};
void showValue(const perturbed_matrix_case& c, std::ostream& os);
rc::Gen<perturbed_matrix_case> perturbed_matrix();

/// An angular rate: exactly zero (1 in 8), or a uniform direction times
/// (1 + f) 2^e, e in [lo, hi] (rad/s).
rc::Gen<vec_in> angular_rate(int lo, int hi);
/// A time step: exactly zero (1 in 8), or (1 + f) 2^-k, k in [0, kmax] (s).
rc::Gen<double> time_step(int kmax);

}  // namespace quatref::prop::gen
