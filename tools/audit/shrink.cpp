// Shrinking failing tests (shrink.hpp).
#include "shrink.hpp"

#include <quatref/vectors/cases.hpp>
#include <quatref/vectors/check.hpp>
#include <quatref/vectors/generate.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

namespace quatref::audit {

namespace {

/// The kind of a failure text of the checker (check.cpp).
std::string kind_of(const std::string& what) {
    for (const char* k : {"> budget", "accepted an input it must refuse", "refused a valid input", "subject failed",
                          "wrong number of outputs"})
        if (what.find(k) != std::string::npos) return k;
    return what;
}

int significant_bits(double x) {
    if (x == 0 || !std::isfinite(x)) return 0;
    int e;
    double m = std::frexp(std::fabs(x), &e);  // m in [0.5, 1)
    int bits = 0;
    while (m != 0 && bits < 64) {
        m = m * 2;
        m -= std::floor(m);
        ++bits;
    }
    return bits;
}

double component_complexity(double x) {
    const double sign = std::signbit(x) ? 0.5 : 0;  // +x is simpler than -x, +0 than -0
    if (x == 0) return sign;
    if (!std::isfinite(x)) return 1 + sign;
    return 1 + sign + significant_bits(x) + std::fabs(static_cast<double>(std::ilogb(x))) / 64;
}

/// The simpler versions of one number.
std::vector<double> simpler(double x) {
    std::vector<double> out;
    if (std::signbit(x)) out.push_back(-x);
    if (x == 0 || !std::isfinite(x)) return out;
    out.push_back(0);
    const int e = std::ilogb(x);
    out.push_back(std::copysign(std::ldexp(1.0, e), x));      // the power of two below |x|
    out.push_back(std::copysign(std::ldexp(1.0, e + 1), x));  // and above
    for (int bits : {2, 3, 4, 8, 16, 26, 40}) {  // the significand cut to `bits` bits
        const double scale = std::ldexp(1.0, bits - 1 - e);
        out.push_back(std::round(x * scale) / scale);
    }
    // The exponent moved towards 0 by a half, a quarter, an eighth of the way, and by one.
    for (int d : {e / 2, e / 4, e / 8, e > 0 ? 1 : e < 0 ? -1 : 0})
        if (d != 0) out.push_back(std::ldexp(x, -d));
    return out;
}

}  // namespace

double complexity(const vec::values& in) {
    double c = 0;
    for (const auto& v : in)
        for (double x : v) c += component_complexity(x);
    return c;
}

shrunk shrink_failure(vec::subject& s, const std::string& op, const vec::values& input, const std::string& failure,
                      const std::filesystem::path& work_dir, int max_rounds) {
    const vec::convention_spec c = s.convention();
    shrunk best{input, failure, 0, 0};
    const std::string want = kind_of(failure);
    std::filesystem::create_directories(work_dir);
    const auto file = work_dir / ("shrink-" + op + ".json");
    // For an input that must be refused, the reference's reason must stay the
    // same too (a reflection must not shrink into the zero matrix, which is
    // refused as singular).
    const auto reasons = [&]() {
        std::map<std::string, std::string> r;
        std::ifstream in(file);
        const auto doc = nlohmann::json::parse(in);
        for (const auto& g : doc["groups"])
            for (const auto& t : g["tests"]) r[t["id"].get<std::string>()] = t.value("reason", "");
        return r;
    };
    std::string want_reason;
    bool first = true;
    for (int round = 0; round < max_rounds; ++round) {
        // One candidate per (component, simpler value), all in one vector file.
        std::vector<vec::test_case> cands;
        std::set<std::vector<std::vector<double>>> seen;
        const double now = complexity(best.input);
        if (first) {  // the original itself, for its reason
            vec::test_case tc;
            tc.op = op;
            tc.conv = c;
            tc.inputs = best.input;
            cands.push_back(tc);
            seen.insert(best.input);
        }
        for (std::size_t i = 0; i < best.input.size(); ++i)
            for (std::size_t k = 0; k < best.input[i].size(); ++k)
                for (double y : simpler(best.input[i][k])) {
                    vec::values in = best.input;
                    in[i][k] = y;
                    if (complexity(in) >= now || !seen.insert(in).second) continue;
                    vec::test_case tc;
                    tc.op = op;
                    tc.conv = c;
                    tc.inputs = in;
                    tc.comment = "shrink candidate";
                    cands.push_back(tc);
                }
        if (cands.empty()) break;
        const std::vector<std::string> ids = vec::write_case_file(file, "shrink", cands, "shrinking a failure of " + op);
        std::map<std::string, std::string> failed;  // id -> failure text
        const vec::check_report rep = vec::run_check(s, {file});
        for (const auto& f : rep.failures) failed[f.id] = f.what;
        const auto why = reasons();
        if (first) {
            first = false;
            if (!ids[0].empty()) want_reason = why.at(ids[0]);
        }
        best.candidates += static_cast<int>(cands.size());
        // The simplest candidate that fails the same way.
        int pick = -1;
        double pick_c = now;
        for (std::size_t j = 0; j < cands.size(); ++j) {
            const auto it = failed.find(ids[j]);
            if (ids[j].empty() || it == failed.end() || kind_of(it->second) != want || why.at(ids[j]) != want_reason) continue;
            const double cj = complexity(cands[j].inputs);
            if (cj < pick_c) pick = static_cast<int>(j), pick_c = cj;
        }
        if (pick < 0) break;
        best.input = cands[static_cast<std::size_t>(pick)].inputs;
        best.failure = failed[ids[static_cast<std::size_t>(pick)]];
        best.rounds = round + 1;
    }
    std::error_code ec;
    std::filesystem::remove(file, ec);
    return best;
}

}  // namespace quatref::audit
