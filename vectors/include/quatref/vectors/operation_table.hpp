// quatref vectors — the operation model: one row per operation, the single
// place that names it (issue 18). Everything else is driven by this table or
// checked against it by a test:
//   - the catalogue (operations(): names, families, signatures, metrics, the
//     exact rewrites between conventions, equations) and the budgets
//     (budget_for) — vectors/src/catalogue.cpp, budgets.cpp;
//   - the dispatch of every static adapter (subject.hpp: a library maps an
//     operation by defining a static function of the row's name);
//   - the operation names of the protocol (tools/PROTOCOL.md) and the tables of
//     vectors/README.md (checked by tests/operation_table_test.py).
// The reference evaluator and the case builder of each operation are found
// by its name and family (evaluate.cpp, cases.hpp); a new operation with no
// evaluator or no cases fails the generator's self-test at once.
//
// A row: X(name, family, input types, input names, outputs, metric,
//          Shuster rule, passive rule, budget, budget anchor, equations)
//   input types: the canonical value types a static adapter's function takes;
//   outputs:     {name, kind} pairs, in order (to_axis_angle has two);
//   metric:      how errors are measured (catalogue.hpp, metric);
//   rules:       how a canonical test becomes an exact Shuster / passive one
//                (catalogue.hpp, rewrite; CONVENTIONS.md);
//   budget:      in the metric's unit, derived in vectors/README.md#<anchor>;
//   equations:   the design document's equation numbers.
// The 72 Euler-angle operations (3 per sequence, 24 sequences) are generated
// from three patterns in catalogue.cpp: they differ only by a sequence name.
#pragma once

namespace quatref::vec {

struct quat_d { double w, x, y, z; };
struct vec3_d { double x, y, z; };
struct mat3_d { double m[3][3]; };  ///< row-major
struct axis_angle_d { vec3_d axis; double angle; };

}  // namespace quatref::vec

#define QUATREF_PARENS_OFF(...) __VA_ARGS__

// clang-format off
#define QUATREF_OPERATIONS(X) \
    X(add, "algebra", (quat_d, quat_d), ("a", "b"), ({"q", kind::quat}), ulp, same, same, 0.5, "add-subtract-scale", "4") \
    X(subtract, "algebra", (quat_d, quat_d), ("a", "b"), ({"q", kind::quat}), ulp, same, same, 0.5, "add-subtract-scale", "4") \
    X(scale, "algebra", (double, quat_d), ("s", "a"), ({"q", kind::quat}), ulp, same, same, 0.5, "add-subtract-scale", "4") \
    X(conjugate, "algebra", (quat_d), ("a"), ({"q", kind::quat}), ulp, same, same, 0, "conjugate", "8") \
    X(product, "product", (quat_d, quat_d), ("a", "b"), ({"q", kind::quat}), normwise, swap_operands, same, 4.03125, "product", "5, 6") \
    X(squared_norm, "norm", (quat_d), ("a"), ({"s", kind::scalar}), ulp, same, same, 4, "squared_norm", "10, 11") \
    X(norm, "norm", (quat_d), ("a"), ({"s", kind::scalar}), ulp, same, same, 3, "norm", "10") \
    X(normalize, "norm", (quat_d), ("a"), ({"q", kind::quat}), ulp, same, same, 4, "normalize", "10") \
    X(inverse, "norm", (quat_d), ("a"), ({"q", kind::quat}), ulp, same, same, 5, "inverse", "9") \
    X(from_axis_angle, "axis_angle", (vec3_d, double), ("axis", "angle"), ({"q", kind::quat}), rotation, same, same, 10, "from_axis_angle", "14") \
    X(to_axis_angle, "axis_angle", (quat_d), ("q"), ({"axis", kind::vec3}, {"angle", kind::scalar}), normwise, same, same, 12, "to_axis_angle", "14") \
    X(rotate, "rotate", (quat_d, vec3_d), ("q", "v"), ({"v", kind::vec3}), normwise, same, conjugate_input, 15, "rotate", "17, 18") \
    X(to_matrix, "matrix", (quat_d), ("q"), ({"m", kind::mat3}), normwise, same, conjugate_input, 12, "to_matrix", "19, 20") \
    X(from_matrix, "from_matrix", (mat3_d), ("m"), ({"q", kind::quat}), rotation, same, transpose_input, 16, "from_matrix", "21, 22") \
    X(error_quaternion, "error_quaternion", (quat_d, quat_d), ("q", "q_desired"), ({"q", kind::quat}), normwise, conjugate_quaternions, same, 9, "error_quaternion", "23") \
    X(derivative, "kinematics", (quat_d, vec3_d), ("q", "w"), ({"q_dot", kind::quat}), normwise, same, same, 3, "derivative", "24, 25") \
    X(propagate, "kinematics", (quat_d, vec3_d, double), ("q", "w", "dt"), ({"q", kind::quat}), normwise, same, same, 16, "propagate", "26, 27") \
    X(exp, "exp_log", (quat_d), ("a"), ({"q", kind::quat}), normwise, same, same, 16, "exp", "-") \
    X(log, "exp_log", (quat_d), ("a"), ({"q", kind::quat}), normwise, same, same, 10, "log", "-") \
    X(from_rotation_vector, "exp_log", (vec3_d), ("r"), ({"q", kind::quat}), rotation, same, same, 16, "from_rotation_vector", "-") \
    X(to_rotation_vector, "exp_log", (quat_d), ("q"), ({"r", kind::vec3}), normwise, same, same, 24, "to_rotation_vector", "-") \
    X(slerp, "slerp", (quat_d, quat_d, double), ("a", "b", "t"), ({"q", kind::quat}), rotation, same, same, 36, "slerp", "-") \
    X(angle_between, "slerp", (quat_d, quat_d), ("a", "b"), ({"angle", kind::scalar}), normwise, same, same, 24, "angle_between", "-") \
    /* CONVENTIONS.md section 14 (the design document's section 5 names them). */ \
    X(to_rodrigues, "rodrigues", (quat_d), ("q"), ({"g", kind::vec3}), normwise, same, same, 4, "to_rodrigues", "sec. 5") \
    X(from_rodrigues, "rodrigues", (vec3_d), ("g"), ({"q", kind::quat}), rotation, same, same, 8, "from_rodrigues", "sec. 5") \
    X(compose_rodrigues, "rodrigues", (vec3_d, vec3_d), ("g2", "g1"), ({"g", kind::vec3}), normwise, same, same, 4, "compose_rodrigues", "sec. 5, 5") \
    X(rodrigues_rate, "rodrigues", (vec3_d, vec3_d), ("g", "w"), ({"g_dot", kind::vec3}), normwise, same, same, 6, "rodrigues_rate", "sec. 5, 24") \
    X(to_mrp, "rodrigues", (quat_d), ("q"), ({"p", kind::vec3}), normwise, same, same, 5, "to_mrp", "sec. 5") \
    X(from_mrp, "rodrigues", (vec3_d), ("p"), ({"q", kind::quat}), rotation, same, same, 10, "from_mrp", "sec. 5") \
    X(mrp_shadow, "rodrigues", (vec3_d), ("p"), ({"p", kind::vec3}), ulp, same, same, 4, "mrp_shadow", "sec. 5") \
    X(mrp_rate, "rodrigues", (vec3_d, vec3_d), ("p", "w"), ({"p_dot", kind::vec3}), normwise, same, same, 19, "mrp_rate", "sec. 5, 24") \
    /* CONVENTIONS.md section 15; the budget is per test, 16 + 2.25 / sin(phi/2) (budgets.cpp). */ \
    X(from_two_vectors, "two_vectors", (vec3_d, vec3_d), ("a", "b"), ({"q", kind::quat}), rotation, same, same, 16, "from_two_vectors", "14, 17, 18")
// clang-format on
