// quatref vectors — the catalogue of operations that golden vectors exist
// for: their inputs, outputs, error metric and which conventions they depend
// on. Shared by the generator, the checker and the subjects; the file format
// (vectors/README.md) names operations, inputs and outputs exactly as here.
#pragma once

#include "operation_table.hpp"

#include <string>
#include <utility>
#include <vector>

namespace quatref::vec {

/// The shape of one input or output value.
enum class kind {
    quat,    ///< 4 numbers, in the file in the group's storage order
    vec3,    ///< 3 numbers (x, y, z)
    mat3,    ///< 9 numbers, row-major
    scalar,  ///< 1 number
};
std::size_t size_of(kind k);
const char* name_of(kind k);

/// How the error of a computed output against the exact value is measured
/// (vectors/README.md, "Metrics"). Units: ulps for `ulp`, u = 2^-53 otherwise.
enum class metric {
    ulp,       ///< max over components of |c - x| / ulp(x)
    normwise,  ///< max over components of |c - x| / (u * scale), scale given per test
    rotation,  ///< max(angle between the rotations of c and x, | |c| - 1 |) / u, double cover folded
    euler,     ///< Euler angles: max(angle between the rotations they make, angle error / kappa, range excess) / u
};
const char* name_of(metric m);
metric metric_from(const std::string& s);

enum class result { valid, invalid, acceptable };
const char* name_of(result r);
result result_from(const std::string& s);

/// The conventions a group's tests are stated in (reference/CONVENTIONS.md).
struct convention_spec {
    std::string product = "hamilton";     ///< hamilton | shuster
    std::string storage = "scalar_first"; ///< scalar_first | scalar_last
    std::string sense = "active";         ///< active | passive
    /// binary64 | binary32: the floating-point format of the inputs, of the
    /// correctly rounded expected values and of the budgets' unit (u = 2^-53 or
    /// 2^-24, ulps of that format). Named in str() only when binary32, so that
    /// binary64 keys and test ids are what they were before binary32 existed.
    std::string precision = "binary64";
    friend bool operator==(const convention_spec&, const convention_spec&) = default;
    std::string str() const { return product + "/" + sense + "/" + storage + (precision == "binary32" ? "/binary32" : ""); }
    bool single() const { return precision == "binary32"; }
};

/// How a test stated in the canonical convention (Hamilton product, active,
/// scalar first) becomes a test of the other value of one convention axis
/// (product: Shuster; sense: passive), exactly: only operand swaps, sign
/// changes of quaternion components and transposes, so the expected values
/// stay the correctly rounded ones and the budgets stay proven. Each rule is a
/// theorem of reference/CONVENTIONS.md, named at its enumerator.
enum class rewrite {
    same,                   ///< the operation does not depend on the axis
    swap_operands,          ///< product: a (x) b = b (.) a (section 2)
    conjugate_quaternions,  ///< error_quaternion: q (x) qd^-1 = conj(q* (.) (qd*)^-1) (sections 2, 8)
    conjugate_input,        ///< rotate, to_matrix: A(q) = R(q*), so passive(q) = active(q*) (section 4)
    transpose_input,        ///< from_matrix: A(q) = M exactly when R(q) = M^T (section 4)
};
const char* name_of(rewrite r);

/// An input contract a subject may declare (issue 18): the inputs it promises
/// to handle. Whether a test is inside is computed from its inputs alone
/// (in_contract), never from its flags or comment. The checker judges the
/// tests inside as always and reports the others apart, unjudged.
struct contract_spec {
    /// k >= 0: every quaternion input q has | |q|^2 - 1 | <= k u (u = 2^-53, or
    /// 2^-24 for binary32 vectors), |q|^2 computed with 136 bits; < 0: any.
    double unit_quaternions = -1;
    bool finite_inputs = false;  ///< no NaN or infinite input component
    /// Every input component is 0 or of magnitude in [2^-64, 2^64]: no squares
    /// that overflow, underflow or go subnormal in binary64.
    bool moderate_magnitudes = false;
    bool any_input() const { return unit_quaternions < 0 && !finite_inputs && !moderate_magnitudes; }
    std::string str() const;  ///< "unit:4,finite,moderate", "any input"
    friend bool operator==(const contract_spec&, const contract_spec&) = default;
};
/// "unit:K", "unit" (K = 4), "finite", "moderate", "any", separated by commas;
/// throws std::invalid_argument.
contract_spec parse_contract(const std::string& spec);

/// The smallest number of in-contract tests an operation may keep under a
/// declared contract: fewer is an input error, never a vacuous pass.
inline constexpr long minimum_in_contract_tests = 20;

struct operation_info {
    std::string name;
    std::string family;  ///< the vector file it lives in: vectors/<family>.json
    std::vector<std::pair<std::string, kind>> inputs;
    std::vector<std::pair<std::string, kind>> outputs;
    metric m;
    rewrite product_rule = rewrite::same;  ///< how a Shuster test follows from a Hamilton one
    rewrite sense_rule = rewrite::same;    ///< how a passive test follows from an active one
    std::string equations;            ///< design-document equations
    double budget = 0;                ///< in the metric's unit (budgets.hpp, budget_for)
    std::string budget_anchor;        ///< the section of vectors/README.md with its derivation
    bool depends_on_product() const { return product_rule != rewrite::same; }  ///< has Hamilton and Shuster groups
    bool depends_on_sense() const { return sense_rule != rewrite::same; }      ///< has active and passive groups
};

const std::vector<operation_info>& operations();

/// For the Euler-angle operations ("from_euler_intrinsic_zyx", "to_euler_extrinsic_xyx",
/// "matrix_to_euler_intrinsic_zyx", ...):
/// the sequence's name ("intrinsic_zyx"); empty for every other operation.
std::string euler_sequence_of(const std::string& op_name);
/// Throws std::invalid_argument for an unknown name.
const operation_info& operation(const std::string& name);

/// Values of one call: one flat vector of doubles per input or output, quaternions in
/// canonical scalar-first order (w, x, y, z) whatever the storage order of the file.
using values = std::vector<std::vector<double>>;

/// Whether the inputs of one call of `op` are inside contract `c` (values
/// canonical; `single`: binary32 vectors, u = 2^-24); when not and `why` is
/// given, the first term broken ("unit quaternions within 4 u").
bool in_contract(const contract_spec& c, const operation_info& op, const values& inputs, bool single,
                 std::string* why = nullptr);

/// Reorder a quaternion between scalar-first (canonical) and a storage order.
std::vector<double> to_storage(const std::string& storage, const std::vector<double>& wxyz);
std::vector<double> from_storage(const std::string& storage, const std::vector<double>& stored);

}  // namespace quatref::vec
