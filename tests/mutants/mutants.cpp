// quatref mutants — the registry: each adapter of mutants.hpp with its bug
// and where such code comes from.
#include "mutants.hpp"

#include <set>
#include <stdexcept>

namespace quatref::prop::mutants {

namespace {

template <class A>
mutant entry(std::string bug, std::string origin, std::string known_survivor = {}) {
    return {A::name, std::move(bug), std::move(origin), [] { return vec::make_static_subject<A>(); }, std::move(known_survivor)};
}

std::vector<mutant> build() {
    using namespace adapters;
    std::vector<mutant> v = {
        // 1-3: the product.
        entry<product_sign_typo>("product's z has + a_y b_x where eq. 5 has - a_y b_x",
                                 "a sign slip in a hand expansion of eq. 5 (the kind of E1 in eq. 1)"),
        entry<product_swapped_xy>("product's x and y components are returned swapped",
                                  "a struct filled in the wrong field order"),
        entry<rotate_swapped_xy>("rotate's x and y components are returned swapped", "the same slip in rotate"),
        entry<shuster_as_hamilton>("product(a, b) computes b (.) a (Shuster, eq. 6) while the convention says Hamilton",
                                   "JPL/Shuster code under a Hamilton label (CONVENTIONS.md)"),
        // 4-6, 8: matrices.
        entry<to_matrix_transposed>("to_matrix returns the passive A = R^T for the active R",
                                    "eq. 19 taken for eq. 18's active matrix (ERRATA E5, convention note)"),
        entry<to_matrix_printed_eq19>("to_matrix is eq. 19 as printed: passive, entries (2,1) and (3,2) wrong",
                                      "ERRATA E5 implemented literally"),
        entry<to_matrix_assumes_unit>("to_matrix omits the division by |q|^2",
                                      "the unit-quaternion formula used for any q (eq. 20 without |q| = 1)"),
        entry<from_matrix_trace_only>("from_matrix always uses the trace branch: w = sqrt(1 + tr)/2, then divides by 4w",
                                      "the one-branch formula of many tutorials (breaks near 180 degrees)"),
        entry<from_matrix_smallest_pivot>("Shepperd's pivot is the smallest of the four 4 q_i^2, not the largest",
                                          "a reversed comparison in the pivot search"),
        entry<from_matrix_printed_eq22>("Shepperd's pair terms are differences, not sums (rows 4-6 of eq. 22 as printed)",
                                        "ERRATA E7 implemented literally"),
        entry<from_matrix_guarded_trace>("the trace branch unless 1 + tr < 1e-6: w down to 5e-4 is divided by",
                                         "a guard against 0/0 mistaken for Shepperd's pivot choice"),
        // 7, 9: kinematics.
        entry<propagate_no_limit>("propagate computes sin(|w| dt/2)/|w| directly: 0/0 at w = 0",
                                  "eq. 27 (psi) transcribed without its limit"),
        entry<propagate_printed_eq26>("propagate applies eq. 26's printed Omega-bar (no -[psi x], wrong sign, scalar-last)",
                                      "ERRATA E9 implemented literally"),
        entry<propagate_euler>("propagate takes the first-order step q + dt q' instead of the exponential",
                               "explicit Euler on eq. 25"),
        entry<propagate_small_angle>("propagate's step uses cos h ~ 1 - h^2/2, sin h ~ h",
                                     "a small-angle approximation of eqs. 26-27 used at every step size"),
        entry<derivative_printed_eq24>("derivative uses eq. 24's printed Omega: row 3 begins with w3 instead of w2",
                                       "ERRATA E8 implemented literally"),
        entry<derivative_no_half>("derivative returns q (.) [0, w], without the 1/2", "eq. 25 with the factor dropped"),
        // 8: normalisation.
        entry<normalize_tiny_unchanged>("normalize returns q unchanged when |q| < 1e-6",
                                        "a divide-by-zero guard with a far too large epsilon"),
        entry<normalize_nearly_unit_unchanged>(
            "normalize returns q unchanged when ||q|^2 - 1| < 1e-6", "an 'already unit' shortcut with a loose tolerance"),
        // 10, 17: inverse, norm.
        entry<inverse_is_conjugate>("inverse returns the conjugate (right only for unit q)", "eq. 9 with |q| = 1 assumed"),
        entry<norm_overflows>("norm is sqrt(w^2 + x^2 + y^2 + z^2) unscaled: overflows from 1e154, underflows below 1e-154",
                              "eq. 10 as written"),
        // 11, 12: slerp.
        entry<slerp_nearly_equal_returns_a>("slerp returns a, ignoring t, when |a.b| > 1 - 1e-6",
                                            "the 'too close to interpolate' shortcut without the lerp"),
        entry<slerp_long_arc>("slerp does not negate b when a.b < 0: takes the longer arc",
                              "slerp written from the 4-D great-circle formula only"),
        entry<slerp_nlerp_when_close>("slerp falls back to the normalised lerp when a.b > 0.9995 (not constant speed)",
                                      "the widely copied slerp listing with DOT_THRESHOLD = 0.9995"),
        // 13, 19, 20: axis-angle, rotation vectors.
        entry<to_axis_angle_acos>("to_axis_angle's angle is 2 acos(w): ill-conditioned near 0",
                                  "the textbook inversion of eq. 14"),
        entry<from_axis_angle_unit_axis>("from_axis_angle does not normalise the axis", "eq. 14 assumes |n| = 1"),
        entry<to_rotation_vector_any_sign>("to_rotation_vector does not pick w >= 0: |r| up to 2 pi",
                                           "double cover ignored (section 3.4)"),
        // 14, 21: the rotation operator.
        entry<rotate_passive>("rotate computes q* v q (passive) while the convention says active",
                              "the passive sandwich under an active label"),
        entry<rotate_conjugate_sandwich>("rotate computes q v q* with q*, not q^-1: scales by |q|^2 for non-unit q",
                                         "ERRATA E10: eq. 18 as printed, for any q"),
        // 15, 18, 22.
        entry<error_quaternion_reversed>("error_quaternion computes qd^-1 (.) q instead of q (.) qd^-1",
                                         "eq. 23's factors in the wrong order"),
        entry<exp_no_limit>("exp computes sin|v|/|v| directly: 0/0 at v = 0", "exp without its small-angle limit"),
        entry<exp_small_angle_threshold>("exp takes sin|v|/|v| = 1 for |v| < 1e-4",
                                         "a small-angle limit with a far too large threshold"),
        entry<angle_between_unfolded>("angle_between uses d.w, not |d.w|: q and -q are 2 pi - angle apart",
                                      "double cover not folded (section 3.4)"),
        // Issue 8: Euler angles, Rodrigues and modified Rodrigues parameters.
        entry<to_euler_asin_middle_angle>("to_euler takes the Tait-Bryan middle angle from asin of the clamped matrix "
                                          "entry: half the digits lost near gimbal lock",
                                          "the textbook b = asin(R_13) (every library that clamps)"),
        entry<to_euler_extrinsic_as_intrinsic>("to_euler reads an extrinsic sequence as the intrinsic one of the same "
                                               "letters", "R_x R_y R_z confused with R_z R_y R_x"),
        entry<rodrigues_rate_passive_sign>("rodrigues_rate uses 1/2 (I - [g x] + g g^T) w: the passive formula with "
                                           "active quaternions", "Schaub-Junkins' eq. 3.134 copied across conventions"),
        entry<to_mrp_no_shadow_switch>("to_mrp returns v / (|q| + q0) for q0 < 0 too: |p| > 1, no switch to the "
                                       "shadow set", "the MRP definition without its canonical sign"),
    };
    std::set<std::string> names;
    for (const auto& m : v)
        if (!names.insert(m.name).second) throw std::logic_error("duplicate mutant name " + m.name);
    return v;
}

}  // namespace

const std::vector<mutant>& mutants() {
    static const std::vector<mutant> all = build();
    return all;
}

}  // namespace quatref::prop::mutants
