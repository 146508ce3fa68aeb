#include <quatref/vectors/catalogue.hpp>

#include <quatref/reference/scalar.hpp>

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <type_traits>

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

namespace {

template <class T>
constexpr kind kind_of() {
    if constexpr (std::is_same_v<T, quat_d>) return kind::quat;
    else if constexpr (std::is_same_v<T, vec3_d>) return kind::vec3;
    else if constexpr (std::is_same_v<T, mat3_d>) return kind::mat3;
    else return kind::scalar;
}

/// The named inputs of a row of the operation table, their kinds from the
/// types its adapters' functions take.
template <class... T>
std::vector<std::pair<std::string, kind>> inputs_of(std::initializer_list<const char*> names) {
    const kind kinds[] = {kind_of<T>()...};
    std::vector<std::pair<std::string, kind>> out;
    std::size_t i = 0;
    for (const char* n : names) out.emplace_back(n, kinds[i++]);
    return out;
}

}  // namespace

const std::vector<operation_info>& operations() {
    static const std::vector<operation_info> ops = [] {
        std::vector<operation_info> ops;
        // One entry per row of the operation table (operation_table.hpp).
#define QUATREF_ROW(NAME, FAMILY, IN_TYPES, IN_NAMES, OUTPUTS, METRIC, SHUSTER, PASSIVE, BUDGET, ANCHOR, EQUATIONS) \
    ops.push_back({#NAME, FAMILY, inputs_of<QUATREF_PARENS_OFF IN_TYPES>({QUATREF_PARENS_OFF IN_NAMES}),          \
                   {QUATREF_PARENS_OFF OUTPUTS}, metric::METRIC, rewrite::SHUSTER, rewrite::PASSIVE, EQUATIONS,    \
                   BUDGET, ANCHOR});
        QUATREF_OPERATIONS(QUATREF_ROW)
#undef QUATREF_ROW
        // CONVENTIONS.md section 13: three operations per sequence, intrinsic
        // then extrinsic, Tait-Bryan then proper Euler; the 24 sequences share
        // one budget derivation each (vectors/README.md).
        using k = kind;
        for (const char* sense : {"intrinsic_", "extrinsic_"})
            for (const char* axes : {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"}) {
                const std::string seq = std::string(sense) + axes;
                ops.push_back({"from_euler_" + seq, "euler", {{"angles", k::vec3}}, {{"q", k::quat}}, metric::rotation,
                               rewrite::same, rewrite::same, "sec. 5", 40, "from_euler"});
                ops.push_back({"to_euler_" + seq, "euler", {{"q", k::quat}}, {{"angles", k::vec3}}, metric::euler,
                               rewrite::same, rewrite::same, "sec. 5", 80, "to_euler"});
                // From an active rotation matrix (of the nearest rotation, as from_matrix).
                ops.push_back({"matrix_to_euler_" + seq, "euler", {{"m", k::mat3}}, {{"angles", k::vec3}}, metric::euler,
                               rewrite::same, rewrite::same, "sec. 5, 21, 22", 96, "matrix_to_euler"});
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

std::string contract_spec::str() const {
    if (any_input()) return "any input";
    std::string s;
    auto add = [&](const std::string& w) { s += (s.empty() ? "" : ",") + w; };
    if (unit_quaternions >= 0) {
        std::ostringstream k;
        k << unit_quaternions;
        add("unit:" + k.str());
    }
    if (finite_inputs) add("finite");
    if (moderate_magnitudes) add("moderate");
    return s;
}

contract_spec parse_contract(const std::string& spec) {
    contract_spec c;
    std::string word;
    auto take = [&](const std::string& w) {
        if (w.empty() || w == "any") return;
        if (w == "finite") c.finite_inputs = true;
        else if (w == "moderate") c.moderate_magnitudes = true;
        else if (w == "unit") c.unit_quaternions = 4;
        else if (w.rfind("unit:", 0) == 0) {
            std::size_t used = 0;
            double k = -1;
            try {
                k = std::stod(w.substr(5), &used);
            } catch (const std::exception&) {
            }
            if (used != w.size() - 5 || !(k >= 0) || !std::isfinite(k))
                throw std::invalid_argument("contract word '" + w + "': unit:K needs a number K >= 0 (u of the precision)");
            c.unit_quaternions = k;
        } else {
            throw std::invalid_argument("unknown contract word '" + w + "' (want unit[:K], finite, moderate, any)");
        }
    };
    for (char ch : spec) {
        if (ch == ',' || ch == ' ') take(word), word.clear();
        else word += ch;
    }
    take(word);
    return c;
}

bool in_contract(const contract_spec& c, const operation_info& op, const values& in, bool single, std::string* why) {
    if (c.any_input()) return true;  // every test of every check without a contract: nothing to look at
    auto out = [&](const char* w) {
        if (why) *why = w;
        return false;
    };
    for (std::size_t i = 0; i < in.size() && i < op.inputs.size(); ++i) {
        for (double x : in[i]) {
            if (c.finite_inputs && !std::isfinite(x)) return out("finite inputs");
            if (c.moderate_magnitudes && x != 0 && !(std::fabs(x) >= 0x1p-64 && std::fabs(x) <= 0x1p64))
                return out("moderate magnitudes");
        }
        if (c.unit_quaternions >= 0 && op.inputs[i].second == kind::quat) {
            using mp = quatref::ref::mpfr_real_t<40>;  // 136 bits, as the checker measures
            mp n2 = 0;
            for (double x : in[i]) {
                if (!std::isfinite(x)) return out("unit quaternions");
                n2 += mp(x) * mp(x);
            }
            const mp dev = abs(n2 - mp(1)) / ldexp(mp(1), single ? -24 : -53);
            if (dev > mp(c.unit_quaternions)) return out("unit quaternions");
        }
    }
    return true;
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
