// The laws for binary32 implementations (properties/README.md, "binary32
// implementations"): the generators draw floats in binary32, the range bounds
// scale, and the laws still catch a float implementation that is off by more
// than its budget. (That reference-float passes every law is in
// properties_test.cpp.)
#include <quatref/properties/generators.hpp>
#include <quatref/properties/suite.hpp>

#include <quatref/vectors/subject.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace {

namespace prop = quatref::prop;
namespace gen = quatref::prop::gen;
namespace vec = quatref::vec;

bool is_float(double x) {
    volatile float f = static_cast<float>(x);  // (volatile: see generators.cpp's to_float)
    return std::isfinite(x) && static_cast<double>(f) == x;
}

/// n values of a generator, drawn as a law would (inside a property, in the
/// current thread's format), flattened to their components.
template <class T>
std::vector<double> draw(const std::function<rc::Gen<T>()>& make, const std::function<void(const T&, std::vector<double>&)>& flat,
                         int n = 300) {
    std::vector<double> out;
    int drawn = 0;
    rc::detail::TestParams params;
    params.maxSuccess = n;
    params.seed = 7;
    struct quiet final : rc::detail::TestListener {
        void onTestCaseFinished(const rc::detail::CaseDescription&) override {}
        void onShrinkTried(const rc::detail::CaseDescription&, bool) override {}
        void onTestFinished(const rc::detail::TestMetadata&, const rc::detail::TestResult&) override {}
    } listener;
    rc::detail::TestMetadata md;
    md.id = "draw";
    rc::detail::checkProperty(rc::detail::toProperty([&] {
                                  flat(*make(), out);
                                  ++drawn;
                              }),
                              md, params, listener, {});
    EXPECT_EQ(drawn, n);
    return out;
}

void flat_q(const prop::quat_in& q, std::vector<double>& o) { o.insert(o.end(), {q.w, q.x, q.y, q.z}); }
void flat_v(const prop::vec_in& v, std::vector<double>& o) { o.insert(o.end(), {v.x, v.y, v.z}); }
void flat_m(const prop::mat_in& m, std::vector<double>& o) {
    for (const auto& r : m.m) o.insert(o.end(), r, r + 3);
}
void flat_d(const double& x, std::vector<double>& o) { o.push_back(x); }

/// Every generator's components, in the current format.
std::vector<std::vector<double>> every_generator() {
    return {
        draw<double>([] { return gen::fraction(); }, flat_d),
        draw<double>([] { return gen::power_of_two(-400, 400); }, flat_d),
        draw<prop::quat_in>([] { return gen::uniform_unit_quaternion(); }, flat_q),
        draw<prop::quat_in>([] { return gen::rotation(); }, flat_q),
        draw<prop::quat_in>([] { return gen::quaternion(-400, 400, 40); }, flat_q),
        draw<prop::quat_in>([] { return gen::near_unit_quaternion(); }, flat_q),
        draw<prop::vec_in>([] { return gen::vector(-500, 500); }, flat_v),
        draw<gen::matrix_case>([] { return gen::shepperd_boundary_matrix(); },
                               [](const gen::matrix_case& c, std::vector<double>& o) { flat_m(c.m, o); }),
        draw<gen::perturbed_matrix_case>([] { return gen::perturbed_matrix(); },
                                         [](const gen::perturbed_matrix_case& c, std::vector<double>& o) { flat_m(c.m, o); }),
        draw<prop::vec_in>([] { return gen::angular_rate(-20, 3); }, flat_v),
        draw<double>([] { return gen::time_step(20); }, flat_d),
    };
}

TEST(Binary32Inputs, EveryGeneratedValueIsAFloatWithinTheScaledRange) {
    const gen::drawing_in f(gen::input_format::binary32);
    const auto all = every_generator();
    for (std::size_t g = 0; g < all.size(); ++g) {
        ASSERT_FALSE(all[g].empty()) << "generator " << g;
        for (double x : all[g]) {
            ASSERT_TRUE(is_float(x)) << "generator " << g << " drew " << std::hexfloat << x << ", not a float";
            // The largest range bound, 500, becomes 62: |x| < 2^64 (a vector's 1 + f < 2).
            ASSERT_LT(std::fabs(x), std::ldexp(1.0, 64)) << "generator " << g;
        }
    }
}

TEST(Binary32Inputs, Binary64DrawsAreNotRestricted) {
    // The control: in binary64 (the default) the same generators draw values
    // that are not floats, and exponents beyond float's range.
    const auto all = every_generator();
    long not_float = 0, beyond = 0;
    for (const auto& g : all)
        for (double x : g) not_float += !is_float(x), beyond += std::fabs(x) > std::ldexp(1.0, 128);
    EXPECT_GT(not_float, 1000);
    EXPECT_GT(beyond, 10);
}

TEST(Binary32Inputs, RangeBoundsAndInputRounding) {
    EXPECT_EQ(gen::range_bound(-250), -250);
    EXPECT_EQ(gen::input_u(), 0x1p-53);
    EXPECT_EQ(gen::to_input(0.1), 0.1);
    const gen::drawing_in f(gen::input_format::binary32);
    EXPECT_EQ(gen::range_bound(-250), -31);
    EXPECT_EQ(gen::range_bound(500), 62);
    EXPECT_EQ(gen::range_bound(100), 12);
    EXPECT_EQ(gen::range_bound(99), 99);  // accuracy bounds stay
    EXPECT_EQ(gen::range_bound(-60), -60);
    EXPECT_EQ(gen::input_u(), 0x1p-24);
    // Every member rounded (g++ 12.2 -O2 once kept only the last: generators.cpp).
    const prop::vec_in v = gen::to_input(prop::vec_in{0.1, 0.2, 0.3});
    EXPECT_TRUE(is_float(v.x) && is_float(v.y) && is_float(v.z)) << std::hexfloat << v.x << " " << v.y << " " << v.z;
    const prop::quat_in q = gen::to_input(prop::quat_in{0.1, 0.2, 0.3, 0.4});
    EXPECT_TRUE(is_float(q.w) && is_float(q.x) && is_float(q.y) && is_float(q.z));
}

/// reference-float with one operation's output off by `scale` in its first
/// component: a float implementation outside its budget.
class skewed final : public vec::subject {
public:
    skewed(std::string op, double scale) : s_(vec::make_builtin_subject("reference-float")), op_(std::move(op)), scale_(scale) {}
    std::string name() const override { return "reference-float, " + op_ + " skewed"; }
    std::string version() const override { return s_->version(); }
    vec::convention_spec convention() const override { return s_->convention(); }
    vec::call_result call(const std::string& op, const vec::values& in) override {
        auto r = s_->call(op, in);
        if (op == op_ && r.st == vec::call_result::status::ok)
            r.outputs[0][0] = static_cast<double>(static_cast<float>(r.outputs[0][0] * scale_));
        return r;
    }

private:
    std::unique_ptr<vec::subject> s_;
    std::string op_;
    double scale_;
};

std::vector<std::string> failed_laws(vec::subject& s) {
    prop::run_options o;
    std::vector<std::string> out;
    for (const auto& r : prop::run_on_subject(s, o))
        if (r.st == prop::law_result::status::failed) out.push_back(r.name);
    return out;
}

TEST(Binary32Laws, CatchAFloatImplementationOffByMoreThanItsBudget) {
    // 1 + 2^-16 = 1 + 256 u: far outside every budget in float's u, far inside
    // anything a binary64 tolerance would notice at float's precision.
    for (const std::string op : {"product", "rotate", "to_matrix", "from_matrix", "normalize", "slerp"}) {
        skewed s(op, 1 + 0x1p-16);
        EXPECT_FALSE(failed_laws(s).empty()) << op << " skewed by 2^-16 passed every law";
    }
    // Within budget (a skew of 1 + 2^-26 = 1/4 u, then rounded to float): no law fails.
    skewed fine("rotate", 1 + 0x1p-26);
    EXPECT_TRUE(failed_laws(fine).empty());
}

}  // namespace
