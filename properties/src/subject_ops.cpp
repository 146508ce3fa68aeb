#include <quatref/properties/ops.hpp>

#include <quatref/vectors/budgets.hpp>

namespace quatref::prop {

namespace {
std::vector<double> flat(const quat<double>& q) { return {q.w, q.x, q.y, q.z}; }
std::vector<double> flat(const vec3<double>& v) { return {v.x, v.y, v.z}; }
std::vector<double> flat(const mat3<double>& m) {
    std::vector<double> r;
    for (const auto& row : m.m) r.insert(r.end(), row.begin(), row.end());
    return r;
}
quat<double> q_of(const std::vector<double>& v) { return {v.at(0), v.at(1), v.at(2), v.at(3)}; }
vec3<double> v_of(const std::vector<double>& v) { return {v.at(0), v.at(1), v.at(2)}; }
mat3<double> m_of(const std::vector<double>& v) {
    mat3<double> m;
    for (std::size_t i = 0; i < 9; ++i) m.m[i / 3][i % 3] = v.at(i);
    return m;
}
/// A benign input per operation, to ask a subject whether it has the operation.
vec::values probe_input(const std::string& op) {
    const auto& info = vec::operation(op);
    vec::values in;
    for (const auto& [name, k] : info.inputs) {
        if (k == vec::kind::quat) in.push_back({0.5, 0.5, 0.5, 0.5});
        else if (k == vec::kind::vec3) in.push_back({0.25, 0.5, 1});
        else if (k == vec::kind::mat3) in.push_back({1, 0, 0, 0, 1, 0, 0, 0, 1});
        else in.push_back({0.5});
    }
    return in;
}
}  // namespace

double budget(const char* op) { return vec::budget_for(vec::operation(op)).budget; }

subject_ops::subject_ops(vec::subject& s) : s_(&s), conv_(s.convention()) {}

bool subject_ops::has(const std::string& op) const {
    auto it = has_.find(op);
    if (it != has_.end()) return it->second;
    bool in_catalogue = false;
    for (const auto& o : vec::operations()) in_catalogue = in_catalogue || o.name == op;
    if (!in_catalogue) return has_[op] = false;  // e.g. opposite_product: the reference's alone
    const auto r = s_->call(op, probe_input(op));
    return has_[op] = r.st != vec::call_result::status::unsupported;
}

vec::values subject_ops::call(const std::string& op, const vec::values& in) const {
    auto r = s_->call(op, in);
    using st = vec::call_result::status;
    if (r.st == st::ok) {
        const auto& info = vec::operation(op);
        if (r.outputs.size() != info.outputs.size()) throw refused(op + ": wrong number of outputs");
        for (std::size_t i = 0; i < r.outputs.size(); ++i)
            if (r.outputs[i].size() != vec::size_of(info.outputs[i].second))
                throw refused(op + ": output of the wrong size");
        return r.outputs;
    }
    if (r.st == st::error) throw refused(op + " refused a valid input: " + r.message);
    if (r.st == st::unsupported) throw refused(op + " is not available");
    throw refused(op + " broke: " + r.message);
}

quat<double> subject_ops::add(const quat<double>& a, const quat<double>& b) const { return q_of(call("add", {flat(a), flat(b)})[0]); }
quat<double> subject_ops::conjugate(const quat<double>& a) const { return q_of(call("conjugate", {flat(a)})[0]); }
quat<double> subject_ops::product(const quat<double>& a, const quat<double>& b) const {
    return q_of(call("product", {flat(a), flat(b)})[0]);
}
double subject_ops::squared_norm(const quat<double>& a) const { return call("squared_norm", {flat(a)})[0].at(0); }
double subject_ops::norm(const quat<double>& a) const { return call("norm", {flat(a)})[0].at(0); }
quat<double> subject_ops::normalize(const quat<double>& a) const { return q_of(call("normalize", {flat(a)})[0]); }
quat<double> subject_ops::inverse(const quat<double>& a) const { return q_of(call("inverse", {flat(a)})[0]); }
quat<double> subject_ops::from_axis_angle(const vec3<double>& axis, double angle) const {
    return q_of(call("from_axis_angle", {flat(axis), {angle}})[0]);
}
axis_angle_of<double> subject_ops::to_axis_angle(const quat<double>& q) const {
    const auto r = call("to_axis_angle", {flat(q)});
    return {v_of(r[0]), r[1].at(0)};
}
vec3<double> subject_ops::rotate(const quat<double>& q, const vec3<double>& v) const {
    return v_of(call("rotate", {flat(q), flat(v)})[0]);
}
mat3<double> subject_ops::to_matrix(const quat<double>& q) const { return m_of(call("to_matrix", {flat(q)})[0]); }
quat<double> subject_ops::from_matrix(const mat3<double>& m) const { return q_of(call("from_matrix", {flat(m)})[0]); }
quat<double> subject_ops::error_quaternion(const quat<double>& q, const quat<double>& qd) const {
    return q_of(call("error_quaternion", {flat(q), flat(qd)})[0]);
}
quat<double> subject_ops::derivative(const quat<double>& q, const vec3<double>& w) const {
    return q_of(call("derivative", {flat(q), flat(w)})[0]);
}
quat<double> subject_ops::propagate(const quat<double>& q, const vec3<double>& w, double dt) const {
    return q_of(call("propagate", {flat(q), flat(w), {dt}})[0]);
}
quat<double> subject_ops::exp(const quat<double>& a) const { return q_of(call("exp", {flat(a)})[0]); }
quat<double> subject_ops::log(const quat<double>& a) const { return q_of(call("log", {flat(a)})[0]); }
quat<double> subject_ops::from_rotation_vector(const vec3<double>& r) const {
    return q_of(call("from_rotation_vector", {flat(r)})[0]);
}
vec3<double> subject_ops::to_rotation_vector(const quat<double>& q) const {
    return v_of(call("to_rotation_vector", {flat(q)})[0]);
}
quat<double> subject_ops::slerp(const quat<double>& a, const quat<double>& b, double t) const {
    return q_of(call("slerp", {flat(a), flat(b), {t}})[0]);
}
double subject_ops::angle_between(const quat<double>& a, const quat<double>& b) const {
    return call("angle_between", {flat(a), flat(b)})[0].at(0);
}
quat<double> subject_ops::from_euler(const std::string& seq, const vec3<double>& a) const {
    return q_of(call("from_euler_" + seq, {flat(a)})[0]);
}
vec3<double> subject_ops::to_euler(const std::string& seq, const quat<double>& q) const {
    return v_of(call("to_euler_" + seq, {flat(q)})[0]);
}
vec3<double> subject_ops::matrix_to_euler(const std::string& seq, const mat3<double>& m) const {
    return v_of(call("matrix_to_euler_" + seq, {flat(m)})[0]);
}
vec3<double> subject_ops::to_rodrigues(const quat<double>& q) const { return v_of(call("to_rodrigues", {flat(q)})[0]); }
quat<double> subject_ops::from_rodrigues(const vec3<double>& g) const { return q_of(call("from_rodrigues", {flat(g)})[0]); }
vec3<double> subject_ops::compose_rodrigues(const vec3<double>& g2, const vec3<double>& g1) const {
    return v_of(call("compose_rodrigues", {flat(g2), flat(g1)})[0]);
}
vec3<double> subject_ops::rodrigues_rate(const vec3<double>& g, const vec3<double>& w) const {
    return v_of(call("rodrigues_rate", {flat(g), flat(w)})[0]);
}
vec3<double> subject_ops::to_mrp(const quat<double>& q) const { return v_of(call("to_mrp", {flat(q)})[0]); }
quat<double> subject_ops::from_mrp(const vec3<double>& p) const { return q_of(call("from_mrp", {flat(p)})[0]); }
vec3<double> subject_ops::mrp_shadow(const vec3<double>& p) const { return v_of(call("mrp_shadow", {flat(p)})[0]); }
vec3<double> subject_ops::mrp_rate(const vec3<double>& p, const vec3<double>& w) const {
    return v_of(call("mrp_rate", {flat(p), flat(w)})[0]);
}

}  // namespace quatref::prop
