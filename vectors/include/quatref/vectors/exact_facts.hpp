// quatref vectors — the decisions that switch a rule or make a value exactly
// zero, made exactly from a case's (dyadic) inputs in GMP rational arithmetic,
// for the operations whose results are irrational (vectors/README.md, "How the
// values are certified"). A multiprecision evaluation never decides these: a
// residue of 1e-60 and an exact 0 look alike to a threshold.
//
// Why the facts are facts. Every irrational result here is built from the
// rational inputs by +, -, *, /, square roots (algebraic numbers) and
// sin, cos, exp, log, atan2 of algebraic arguments. By the Lindemann-
// Weierstrass theorem (Baker's form: e^b1, ..., e^bn are linearly independent
// over the algebraic numbers when b1..bn are distinct algebraic numbers):
//   (L1) sin t = 0 and cos t != 0 ... only at t = 0; for algebraic t != 0,
//        cos t, sin t and 1 are linearly independent over the algebraics;
//   (L2) atan2(y, x) of algebraic (x, y) != 0 is 0 iff y = 0 < x, pi iff
//        y = 0 > x, and otherwise neither (e^(i atan2) = (x + i y)/|(x, y)| is
//        algebraic, so atan2 is 0 or transcendental, and not a multiple of pi);
//   (L3) ln y of algebraic y > 0 is 0 iff y = 1; e^t != 0;
//   (L4) a sum of terms c_k e^(i b_k) with algebraic c_k and real algebraic b_k
//        is 0 iff, after collecting the terms with equal b_k, every c_k is 0.
// Each function below cites the rule it uses.
#pragma once

#include "cases.hpp"

#include <quatref/reference/euler.hpp>

#include <string>
#include <vector>

namespace quatref::vec {

/// What is known exactly about one output component.
enum class fact : unsigned char {
    none,     ///< nothing: the value is certified by its enclosure alone
    zero,     ///< exactly 0
    plus_pi,  ///< exactly pi (an angle on its range's closed end, (-pi, pi])
};

struct exact_facts {
    /// Per output, per component (canonical order): empty when nothing is known.
    std::vector<std::vector<fact>> outputs;
    /// to_euler / matrix_to_euler: gimbal lock, decided exactly; `detect` when
    /// the decision needs the nearest rotation's enclosure (`lock_needs_enclosure`).
    ref::euler_lock lock = ref::euler_lock::detect;
    bool lock_needs_enclosure = false;
    /// from_matrix / matrix_to_euler: the sign of det M, exactly (-1, 0, 1);
    /// 2 when not a matrix operation.
    int det_sign = 2;
    /// slerp: the sign of a . b, exactly (the arc taken; 0: both are shortest).
    int dot_sign = 2;
};

/// The exact facts of a case with finite inputs (for non-finite inputs, the
/// reference's refusal decides and nothing is known here).
exact_facts facts_of(const test_case& c);

/// The operations computed in exact rational arithmetic (their results are
/// rational functions of the inputs): no facts needed, every digit is exact.
bool rational_op(const std::string& op);

}  // namespace quatref::vec
