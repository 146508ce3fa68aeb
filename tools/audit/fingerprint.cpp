// The probes of fingerprint.hpp. Every question uses exactly representable or
// well-conditioned inputs (quarter and three-quarter turns, basis
// quaternions) and answers with a tolerance of 1e-6, far above any rounding
// and far below the difference between two conventions (a sign or a factor).
#include "fingerprint.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

namespace quatref::audit {

namespace {

using vec::values;
using vec::call_result;

constexpr double kS = 0.70710678118654752440;  // sqrt(1/2), rounded: the probes' tolerance covers it
constexpr double kTol = 1e-6;

std::optional<values> ask(vec::subject& s, const char* op, const values& in) {
    const call_result r = s.call(op, in);
    if (r.st != call_result::status::ok) return std::nullopt;
    for (const auto& o : r.outputs)
        for (double x : o)
            if (!std::isfinite(x)) return r.outputs;  // answered, but compare() will say no
    return r.outputs;
}
bool near(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!(std::fabs(a[i] - b[i]) <= kTol)) return false;
    return true;
}
std::vector<double> negated(std::vector<double> a) {
    for (double& x : a) x = -x;
    return a;
}
std::string show(const std::vector<double>& v) {
    std::string s = "(";
    char b[32];
    for (std::size_t i = 0; i < v.size(); ++i) {
        std::snprintf(b, sizeof b, "%.6g", v[i] == 0 ? 0.0 : v[i]);  // -0 printed as 0
        s += (i ? ", " : "") + std::string(b);
    }
    return s + ")";
}
std::string show_answer(const std::optional<values>& a) {
    if (!a) return "no answer";
    std::string s;
    for (const auto& o : *a) s += (s.empty() ? "" : " ") + show(o);
    return s;
}

// Canonical (w, x, y, z) quaternions and the active matrix of a quarter turn about z.
const std::vector<double> kOne = {1, 0, 0, 0}, kI = {0, 1, 0, 0}, kJ = {0, 0, 1, 0}, kK = {0, 0, 0, 1};
const std::vector<double> kQz = {kS, 0, 0, kS};                  // a quarter turn about z
const std::vector<double> kRz = {0, -1, 0, 1, 0, 0, 0, 0, 1};    // its active matrix, row-major: x -> y
const std::vector<double> kRzT = {0, 1, 0, -1, 0, 0, 0, 0, 1};   // the transpose

trait product_trait(vec::subject& s) {
    if (auto p = ask(s, "product", {kI, kJ})) {
        const std::string ev = "product(i, j) = " + show_answer(p);
        if (near((*p)[0], kK)) return {"product", "hamilton", ev + " = k"};
        if (near((*p)[0], negated(kK))) return {"product", "shuster", ev + " = -k"};
        return {"product", "unknown", ev + ": neither k nor -k"};
    }
    // error_quaternion(q, qd) is q (.) qd^-1 (Hamilton) or q (x) qd^-1 = qd^-1 (.) q
    // (Shuster): for q = i, qd = -j (qd^-1 = j) that is k or -k.
    if (auto e = ask(s, "error_quaternion", {kI, negated(kJ)})) {
        const std::string ev = "no product; error_quaternion(i, -j) = " + show_answer(e);
        if (near((*e)[0], kK)) return {"product", "hamilton", ev + " = i j (Hamilton)"};
        if (near((*e)[0], negated(kK))) return {"product", "shuster", ev + " = j i (Shuster)"};
        return {"product", "unknown", ev + ": neither k nor -k"};
    }
    return {"product", "n/a", "neither product nor error_quaternion: no operation depends on the product"};
}

/// "active", "passive" or "" from a row-major matrix of the quarter turn about z.
std::string matrix_sense(const std::vector<double>& m) {
    if (near(m, kRz)) return "active";
    if (near(m, kRzT)) return "passive";
    return "";
}

}  // namespace

trait probe_storage(vec::subject& raw) {
    // [1, 0, 0, 0] on the wire is the identity when the scalar comes first, and
    // i (a half turn about x) when it comes last; [0, 0, 0, 1] the other way round.
    const std::vector<double> first = {1, 0, 0, 0}, last = {0, 0, 0, 1}, y = {0, 1, 0};
    if (auto a = ask(raw, "rotate", {first, y}), b = ask(raw, "rotate", {last, y}); a && b) {
        const std::string ev = "rotate([1,0,0,0], y) = " + show_answer(a) + ", rotate([0,0,0,1], y) = " + show_answer(b);
        if (near((*a)[0], y) && near((*b)[0], negated(y))) return {"storage", "scalar_first", ev};
        if (near((*b)[0], y) && near((*a)[0], negated(y))) return {"storage", "scalar_last", ev};
        return {"storage", "unknown", ev + ": neither slot acts as the identity"};
    }
    const std::vector<double> identity = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    if (auto a = ask(raw, "to_matrix", {first}), b = ask(raw, "to_matrix", {last}); a && b) {
        const std::string ev = "to_matrix([1,0,0,0]) = " + show_answer(a) + ", to_matrix([0,0,0,1]) = " + show_answer(b);
        if (near((*a)[0], identity) && !near((*b)[0], identity)) return {"storage", "scalar_first", ev};
        if (near((*b)[0], identity) && !near((*a)[0], identity)) return {"storage", "scalar_last", ev};
        return {"storage", "unknown", ev};
    }
    // 1 1 = 1 when [1,0,0,0] is the scalar one; i i = -1 when it is i.
    if (auto p = ask(raw, "product", {first, first})) {
        const std::string ev = "product([1,0,0,0], [1,0,0,0]) = " + show_answer(p);
        if (near((*p)[0], first)) return {"storage", "scalar_first", ev + " (1 1 = 1)"};
        if (near((*p)[0], {0, 0, 0, -1})) return {"storage", "scalar_last", ev + " (i i = -1)"};
        return {"storage", "unknown", ev};
    }
    if (auto q = ask(raw, "from_axis_angle", {{0, 0, 1}, {0}})) {
        const std::string ev = "from_axis_angle(z, 0) = " + show_answer(q);
        if (near((*q)[0], first)) return {"storage", "scalar_first", ev};
        if (near((*q)[0], last)) return {"storage", "scalar_last", ev};
        return {"storage", "unknown", ev};
    }
    return {"storage", "unknown", "none of rotate, to_matrix, product, from_axis_angle answered"};
}

fingerprint probe(vec::subject& s, vec::subject* raw, const vec::convention_spec& declared) {
    fingerprint f;
    f.convention = declared;
    auto problem = [&](const std::string& p) {
        f.consistent = false;
        f.problems.push_back(p);
    };
    // A probed value of a convention axis that is not the declared one.
    auto contradiction = [&](const char* axis, const std::string& probed, const std::string& declared_value) {
        problem(std::string(axis) + " probed " + probed + ", declared " + declared_value);
        f.contradictions.push_back(std::string(axis) + ": the answers look " + probed + "; declared " + declared_value);
    };

    // Storage.
    if (raw) {
        trait t = probe_storage(*raw);
        if (t.value == "scalar_first" || t.value == "scalar_last") {
            f.convention.storage = t.value;
            if (t.value != declared.storage) contradiction("storage", t.value, declared.storage);
        } else {
            problem("storage order could not be probed: " + t.evidence);
        }
        f.traits.push_back(t);
    } else {
        // In process the adapter reorders; what can be checked is that its
        // canonical identity and basis act as they should.
        auto a = ask(s, "rotate", {kOne, {0, 1, 0}});
        auto p = ask(s, "product", {kOne, kI});
        std::string ev = "in-process adapter (declared " + declared.storage + ", reordered by the adapter): ";
        bool ok = true, asked = false;
        if (a) ev += "rotate(1, y) = " + show_answer(a), ok = ok && near((*a)[0], {0, 1, 0}), asked = true;
        if (p) ev += std::string(asked ? ", " : "") + "product(1, i) = " + show_answer(p), ok = ok && near((*p)[0], kI), asked = true;
        if (!asked) ev += "no rotate or product to check it with";
        f.traits.push_back({"storage", asked ? (ok ? declared.storage : "inconsistent") : declared.storage, ev});
        if (asked && !ok) problem("the adapter's canonical identity does not act as the identity: " + ev);
    }

    // Precision: float inputs (exact in both formats) whose exact results need
    // about 48 bits; a double library answers with ~53-bit numbers, a float one
    // with numbers that are floats (a double result is a float by chance with
    // probability about 2^-29 per component).
    {
        const std::vector<double> a = {0.300000011920928955078125, 0.4000000059604644775390625, 0.5, 0.699999988079071044921875};
        const std::vector<double> b = {0.100000001490116119384765625, 0.699999988079071044921875, 0.20000000298023223876953125, 0.5};
        const std::vector<double> v = {0.100000001490116119384765625, 0.20000000298023223876953125, 0.699999988079071044921875};
        std::optional<values> r;
        std::string what;
        if ((r = ask(s, "product", {a, b}))) what = "product(a, b)";
        else if ((r = ask(s, "rotate", {a, v}))) what = "rotate(a, v)";
        else if ((r = ask(s, "to_matrix", {a}))) what = "to_matrix(a)";
        else if ((r = ask(s, "from_axis_angle", {v, {a[0]}}))) what = "from_axis_angle(v, a0)";
        if (!r) {
            f.traits.push_back({"precision", "n/a", "none of product, rotate, to_matrix, from_axis_angle answered"});
        } else {
            bool all_float = true;
            for (const auto& o : *r)
                for (double x : o) all_float = all_float && std::isfinite(x) && static_cast<double>(static_cast<float>(x)) == x;
            const std::string p = all_float ? "binary32" : "binary64";
            f.traits.push_back({"precision", p, what + " with float inputs = " + show_answer(r) +
                                                    (all_float ? ": every component is a float" : ": not all components are floats")});
            f.convention.precision = p;
            if (p != declared.precision) contradiction("precision", p, declared.precision);
        }
    }

    // Product.
    trait pt = product_trait(s);
    if (pt.value == "hamilton" || pt.value == "shuster") {
        f.convention.product = pt.value;
        if (pt.value != declared.product) contradiction("product", pt.value, declared.product);
    } else if (pt.value == "unknown") {
        problem("product convention unknown: " + pt.evidence);
    }
    f.traits.push_back(pt);

    // Rotation sense, from rotate, to_matrix and from_matrix; the matrix layout
    // from whether to_matrix agrees with rotate.
    const auto r = ask(s, "rotate", {kQz, {1, 0, 0}});
    const auto m = ask(s, "to_matrix", {kQz});
    const auto q = ask(s, "from_matrix", {kRz});
    std::string rs, ms = m ? matrix_sense((*m)[0]) : "", qs;
    if (r) rs = near((*r)[0], {0, 1, 0}) ? "active" : near((*r)[0], {0, -1, 0}) ? "passive" : "";
    if (q) {
        const auto& v = (*q)[0];
        if (near(v, kQz) || near(v, negated(kQz))) qs = "active";
        else if (near(v, {kS, 0, 0, -kS}) || near(v, {-kS, 0, 0, kS})) qs = "passive";
    }
    std::string ev = "quarter turn q = (s, 0, 0, s) about z: rotate(q, x) = " + show_answer(r) +
                     "; to_matrix(q) = " + show_answer(m) + "; from_matrix(R) = " + show_answer(q) +
                     " for R = " + show(kRz) + " (x -> y)";
    std::string sense = !rs.empty() ? rs : !ms.empty() ? ms : qs;
    if (!r && !m && !q) sense = "n/a";
    if (sense.empty()) {
        problem("rotation sense unknown: " + ev);
        sense = "unknown";
    } else if (sense != "n/a") {
        f.convention.sense = sense;
        if (sense != declared.sense) contradiction("rotation", sense, declared.sense);
    }
    f.traits.push_back({"rotation", sense, ev});
    std::string layout = "n/a";
    if (m) {
        if (ms.empty()) layout = "unknown", problem("to_matrix of a quarter turn is neither R nor R^T: " + show_answer(m));
        else if (r && !rs.empty()) layout = ms == rs ? "row-major (to_matrix(q) v = rotate(q, v))"
                                                     : "column-major, or a matrix of the opposite sense (to_matrix(q)^T v = rotate(q, v))";
        else layout = "row-major read as " + ms + " (no rotate to compare with)";
        if (r && !rs.empty() && !ms.empty() && ms != rs) problem("to_matrix is the transpose of rotate's matrix");
    }
    if (q && m && !qs.empty() && !ms.empty() && qs != ms) problem("from_matrix is not the inverse of to_matrix's layout");
    if (q && qs.empty()) problem("from_matrix of a quarter turn is neither q nor q^-1: " + show_answer(q));
    f.traits.push_back({"matrix_layout", layout, "to_matrix(q) against rotate(q, .) for the quarter turn above"});

    // Angle range of to_axis_angle: a three-quarter turn about z, (-s, 0, 0, s).
    if (auto aa = ask(s, "to_axis_angle", {{-kS, 0, 0, kS}})) {
        const auto& axis = (*aa)[0];
        const double a = (*aa)[1][0];
        const std::string e = "to_axis_angle of a 3/4 turn about z, (-s, 0, 0, s): axis " + show(axis) + ", angle " + show({a});
        constexpr double pi = 3.14159265358979323846;
        std::string v = "other";
        if (std::fabs(a - pi / 2) < kTol && near(axis, {0, 0, -1})) v = "[0, pi] (pi/2 about -z)";
        else if (std::fabs(a - 3 * pi / 2) < kTol && near(axis, {0, 0, 1})) {
            // Closed or open at 2 pi: what does -1 (a full turn) give?
            const auto full = ask(s, "to_axis_angle", {{-1, 0, 0, 0}});
            const bool closed = full && std::fabs((*full)[1][0] - 2 * pi) < kTol;
            v = closed ? "[0, 2pi] (3pi/2 about z; 2pi for -1)" : "[0, 2pi) (3pi/2 about z)";
        }
        else if (std::fabs(a + pi / 2) < kTol && near(axis, {0, 0, 1})) v = "(-pi, pi] (-pi/2 about z)";
        if (v == "other") problem("to_axis_angle of a three-quarter turn is not that rotation in any usual range: " + e);
        f.traits.push_back({"axis_angle_range", v, e});
    } else {
        f.traits.push_back({"axis_angle_range", "n/a", "no to_axis_angle"});
    }

    // Canonical sign: from_matrix near a half turn, where Shepperd's pivot is not w,
    // and from_axis_angle past a half turn.
    {
        std::string e, v;
        int w_nonneg = 0, asked = 0;
        // Quaternions with w > 0 small: (c, s n) for angles 170 and 179 degrees about (1, 2, 3)/sqrt(14).
        for (double deg : {170.0, 179.0}) {
            const double h = deg * 3.14159265358979323846 / 360, c = std::cos(h), sn = std::sin(h) / std::sqrt(14.0);
            const double w = c, x = sn, y = 2 * sn, z = 3 * sn;
            const std::vector<double> rm = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                                            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                                            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)};
            // In the probed sense the same matrix belongs to (w, x, y, z) (active) or (w, -x, -y, -z) (passive): w's sign is the question either way.
            if (auto a = ask(s, "from_matrix", {rm})) {
                ++asked;
                w_nonneg += (*a)[0][0] >= 0;
                e += (e.empty() ? "" : "; ") + std::string("from_matrix(R(") + std::to_string(static_cast<int>(deg)) + " deg)) = " + show_answer(a);
            }
        }
        if (auto a = ask(s, "from_axis_angle", {{0, 0, 1}, {3 * 3.14159265358979323846 / 2}})) {
            e += (e.empty() ? "" : "; ") + std::string("from_axis_angle(z, 3pi/2) = ") + show_answer(a);
            v = (*a)[0][0] < 0 ? "from_axis_angle keeps w < 0 past a half turn" : "from_axis_angle returns w >= 0";
        }
        if (asked) v = (w_nonneg == asked ? std::string("from_matrix returns w >= 0") : std::string("from_matrix may return w < 0")) +
                       (v.empty() ? "" : "; " + v);
        f.traits.push_back({"canonical_sign", v.empty() ? "n/a" : v, e.empty() ? "no from_matrix or from_axis_angle" : e});
    }

    // Non-unit input: 2q rotates by the same rotation if the library normalises.
    {
        std::string v, e;
        const std::vector<double> q2 = {2 * kS, 0, 0, 2 * kS};
        if (auto a = ask(s, "rotate", {q2, {1, 0, 0}})) {
            const double len = std::hypot((*a)[0][0], (*a)[0][1], (*a)[0][2]);
            e += "rotate(2q, x) = " + show_answer(a);
            v += std::fabs(len - 1) < kTol ? "rotate normalises" : std::fabs(len - 4) < kTol ? "rotate scales by |q|^2 (q v q*)" : "rotate assumes |q| = 1 (|rotate(2q, x)| = " + show({len}) + ")";
        }
        if (auto a = ask(s, "to_matrix", {q2})) {
            // R(q) of the quarter turn has R00 = 0, R10 = 1; |q|^2 R(q) has R10 = 4;
            // the unit-quaternion formula I + 2w[v x] + 2[v x]^2 gives R00 = -3.
            const double r00 = (*a)[0][0], r10 = (*a)[0][3];
            e += (e.empty() ? "" : "; ") + std::string("to_matrix(2q) = ") + show_answer(a);
            std::string t = "to_matrix: other";
            if (std::fabs(r00) < kTol && std::fabs(r10 - 1) < kTol) t = "to_matrix normalises";
            else if (std::fabs(r00) < kTol && std::fabs(r10 - 4) < kTol) t = "to_matrix scales by |q|^2";
            else if (std::fabs(r00 + 3) < kTol) t = "to_matrix assumes |q| = 1 (unit formula: R(2q) is no rotation)";
            v += (v.empty() ? "" : "; ") + t;
        }
        if (auto a = ask(s, "from_axis_angle", {{0, 0, 2}, {3.14159265358979323846 / 2}})) {
            const auto& qq = (*a)[0];
            const double n = std::sqrt(qq[0] * qq[0] + qq[1] * qq[1] + qq[2] * qq[2] + qq[3] * qq[3]);
            e += (e.empty() ? "" : "; ") + std::string("from_axis_angle((0,0,2), pi/2) = ") + show_answer(a);
            v += (v.empty() ? "" : "; ") + std::string(std::fabs(n - 1) < kTol ? "axis normalised" : "axis not normalised (|q| = " + show({n}) + ")");
        }
        f.traits.push_back({"non_unit", v.empty() ? "n/a" : v, e.empty() ? "no rotate, to_matrix or from_axis_angle" : e});
    }

    // Euler angles: each function's real sequence, ranges and gimbal-lock rule.
    std::vector<std::string> euler_problems;
    f.euler = probe_euler(s, euler_problems);
    for (const auto& p : euler_problems) problem(p);
    return f;
}

}  // namespace quatref::audit
