#include <quatref/vectors/catalogue.hpp>

#include <stdexcept>

namespace quatref::vec {

std::size_t size_of(kind k) {
    switch (k) {
        case kind::quat: return 4;
        case kind::vec3: return 3;
        case kind::mat3: return 9;
        case kind::scalar: return 1;
    }
    return 0;
}
const char* name_of(kind k) {
    switch (k) {
        case kind::quat: return "quat";
        case kind::vec3: return "vec3";
        case kind::mat3: return "mat3";
        case kind::scalar: return "scalar";
    }
    return "?";
}
const char* name_of(metric m) {
    switch (m) {
        case metric::ulp: return "ulp";
        case metric::normwise: return "normwise";
        case metric::rotation: return "rotation";
        case metric::euler: return "euler";
    }
    return "?";
}
metric metric_from(const std::string& s) {
    if (s == "ulp") return metric::ulp;
    if (s == "normwise") return metric::normwise;
    if (s == "rotation") return metric::rotation;
    if (s == "euler") return metric::euler;
    throw std::invalid_argument("unknown metric '" + s + "'");
}
const char* name_of(rewrite r) {
    switch (r) {
        case rewrite::same: return "same tests";
        case rewrite::swap_operands: return "operands swapped";
        case rewrite::conjugate_quaternions: return "every quaternion conjugated";
        case rewrite::conjugate_input: return "input quaternion conjugated";
        case rewrite::transpose_input: return "input matrix transposed";
    }
    return "?";
}
const char* name_of(result r) {
    switch (r) {
        case result::valid: return "valid";
        case result::invalid: return "invalid";
        case result::acceptable: return "acceptable";
    }
    return "?";
}
result result_from(const std::string& s) {
    if (s == "valid") return result::valid;
    if (s == "invalid") return result::invalid;
    if (s == "acceptable") return result::acceptable;
    throw std::invalid_argument("unknown result '" + s + "'");
}

const std::vector<operation_info>& operations() {
    using k = kind;
    using m = metric;
    using r = rewrite;
    static const std::vector<operation_info> ops = [] {
    std::vector<operation_info> ops = {
        {"add", "algebra", {{"a", k::quat}, {"b", k::quat}}, {{"q", k::quat}}, m::ulp, r::same, r::same, "4"},
        {"subtract", "algebra", {{"a", k::quat}, {"b", k::quat}}, {{"q", k::quat}}, m::ulp, r::same, r::same, "4"},
        {"scale", "algebra", {{"s", k::scalar}, {"a", k::quat}}, {{"q", k::quat}}, m::ulp, r::same, r::same, "4"},
        {"conjugate", "algebra", {{"a", k::quat}}, {{"q", k::quat}}, m::ulp, r::same, r::same, "8"},
        {"product", "product", {{"a", k::quat}, {"b", k::quat}}, {{"q", k::quat}}, m::normwise, r::swap_operands, r::same, "5, 6"},
        {"squared_norm", "norm", {{"a", k::quat}}, {{"s", k::scalar}}, m::ulp, r::same, r::same, "10, 11"},
        {"norm", "norm", {{"a", k::quat}}, {{"s", k::scalar}}, m::ulp, r::same, r::same, "10"},
        {"normalize", "norm", {{"a", k::quat}}, {{"q", k::quat}}, m::ulp, r::same, r::same, "10"},
        {"inverse", "norm", {{"a", k::quat}}, {{"q", k::quat}}, m::ulp, r::same, r::same, "9"},
        {"from_axis_angle", "axis_angle", {{"axis", k::vec3}, {"angle", k::scalar}}, {{"q", k::quat}}, m::rotation,
         r::same, r::same, "14"},
        {"to_axis_angle", "axis_angle", {{"q", k::quat}}, {{"axis", k::vec3}, {"angle", k::scalar}}, m::normwise,
         r::same, r::same, "14"},
        {"rotate", "rotate", {{"q", k::quat}, {"v", k::vec3}}, {{"v", k::vec3}}, m::normwise, r::same, r::conjugate_input, "17, 18"},
        {"to_matrix", "matrix", {{"q", k::quat}}, {{"m", k::mat3}}, m::normwise, r::same, r::conjugate_input, "19, 20"},
        {"from_matrix", "from_matrix", {{"m", k::mat3}}, {{"q", k::quat}}, m::rotation, r::same, r::transpose_input, "21, 22"},
        {"error_quaternion", "error_quaternion", {{"q", k::quat}, {"q_desired", k::quat}}, {{"q", k::quat}},
         m::normwise, r::conjugate_quaternions, r::same, "23"},
        {"derivative", "kinematics", {{"q", k::quat}, {"w", k::vec3}}, {{"q_dot", k::quat}}, m::normwise, r::same, r::same,
         "24, 25"},
        {"propagate", "kinematics", {{"q", k::quat}, {"w", k::vec3}, {"dt", k::scalar}}, {{"q", k::quat}},
         m::normwise, r::same, r::same, "26, 27"},
        {"exp", "exp_log", {{"a", k::quat}}, {{"q", k::quat}}, m::normwise, r::same, r::same, "-"},
        {"log", "exp_log", {{"a", k::quat}}, {{"q", k::quat}}, m::normwise, r::same, r::same, "-"},
        {"from_rotation_vector", "exp_log", {{"r", k::vec3}}, {{"q", k::quat}}, m::rotation, r::same, r::same, "-"},
        {"to_rotation_vector", "exp_log", {{"q", k::quat}}, {{"r", k::vec3}}, m::normwise, r::same, r::same, "-"},
        {"slerp", "slerp", {{"a", k::quat}, {"b", k::quat}, {"t", k::scalar}}, {{"q", k::quat}}, m::rotation, r::same, r::same, "-"},
        {"angle_between", "slerp", {{"a", k::quat}, {"b", k::quat}}, {{"angle", k::scalar}}, m::normwise, r::same, r::same, "-"},
        // CONVENTIONS.md section 14 (the design document's section 5 names them).
        {"to_rodrigues", "rodrigues", {{"q", k::quat}}, {{"g", k::vec3}}, m::normwise, r::same, r::same, "sec. 5"},
        {"from_rodrigues", "rodrigues", {{"g", k::vec3}}, {{"q", k::quat}}, m::rotation, r::same, r::same, "sec. 5"},
        {"compose_rodrigues", "rodrigues", {{"g2", k::vec3}, {"g1", k::vec3}}, {{"g", k::vec3}}, m::normwise, r::same, r::same, "sec. 5, 5"},
        {"rodrigues_rate", "rodrigues", {{"g", k::vec3}, {"w", k::vec3}}, {{"g_dot", k::vec3}}, m::normwise, r::same, r::same, "sec. 5, 24"},
        {"to_mrp", "rodrigues", {{"q", k::quat}}, {{"p", k::vec3}}, m::normwise, r::same, r::same, "sec. 5"},
        {"from_mrp", "rodrigues", {{"p", k::vec3}}, {{"q", k::quat}}, m::rotation, r::same, r::same, "sec. 5"},
        {"mrp_shadow", "rodrigues", {{"p", k::vec3}}, {{"p", k::vec3}}, m::ulp, r::same, r::same, "sec. 5"},
        {"mrp_rate", "rodrigues", {{"p", k::vec3}, {"w", k::vec3}}, {{"p_dot", k::vec3}}, m::normwise, r::same, r::same,
         "sec. 5, 24"},
    };
    // CONVENTIONS.md section 13: one pair of operations per sequence, intrinsic
    // then extrinsic, Tait-Bryan then proper Euler.
    for (const char* sense : {"intrinsic_", "extrinsic_"})
        for (const char* axes : {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"}) {
            const std::string seq = std::string(sense) + axes;
            ops.push_back({"from_euler_" + seq, "euler", {{"angles", k::vec3}}, {{"q", k::quat}}, m::rotation, r::same,
                           r::same, "sec. 5"});
            ops.push_back({"to_euler_" + seq, "euler", {{"q", k::quat}}, {{"angles", k::vec3}}, m::euler, r::same, r::same,
                           "sec. 5"});
            // From an active rotation matrix (of the nearest rotation, as from_matrix).
            ops.push_back({"matrix_to_euler_" + seq, "euler", {{"m", k::mat3}}, {{"angles", k::vec3}}, m::euler, r::same,
                           r::same, "sec. 5, 21, 22"});
        }
    return ops;
    }();
    return ops;
}

std::string euler_sequence_of(const std::string& op) {
    for (const char* prefix : {"from_euler_", "to_euler_", "matrix_to_euler_"})
        if (op.rfind(prefix, 0) == 0) return op.substr(std::string(prefix).size());
    return "";
}

const operation_info& operation(const std::string& name) {
    for (const auto& op : operations())
        if (op.name == name) return op;
    throw std::invalid_argument("unknown operation '" + name + "'");
}

std::vector<double> to_storage(const std::string& storage, const std::vector<double>& q) {
    if (storage == "scalar_last") return {q[1], q[2], q[3], q[0]};
    return q;
}
std::vector<double> from_storage(const std::string& storage, const std::vector<double>& s) {
    if (storage == "scalar_last") return {s[3], s[0], s[1], s[2]};
    return s;
}

}  // namespace quatref::vec
