// quatref::fast::batch::propagate (impl/src/batch/propagate.hpp) on every ISA
// this CPU supports (the others are skipped, and say so):
//   - against the closed form q (.) [cos H, sin H w/|w|], H = |w| dt/2, of
//     eqs. 26-27 (corrected, reference/ERRATA.md E9) in MPFR: within
//     propagate's budget, and as accurate as the scalar loop with libm
//     (fast::propagate) on the same inputs;
//   - against fast::propagate element by element: random inputs with edge
//     inputs mixed into chunks, every length 0..3W+1, zero and tiny rates,
//     h near the kernel's bound and beyond it, in place, invalid input;
//   - the golden vectors (vectors/kinematics.json) through the batch call.
// Expected values come from MPFR, from fast::propagate (which the golden
// vectors validate) or from exact arithmetic stated at each test.
#include "propagate_support.hpp"
#include "test_seed.hpp"

#include <quatref/vectors/check.hpp>

#include <filesystem>

namespace {

using namespace quatref::test;

class PropagateOnEachIsa : public OnEachIsa {
protected:
    bool fused() const { return GetParam() != b::isa::portable; }
};

f::quat random_quat(splitmix64& g) { return {g.signed_unit(), g.signed_unit(), g.signed_unit(), g.signed_unit()}; }
f::vec3 random_direction(splitmix64& g) {
    for (;;) {
        const f::vec3 v{g.signed_unit(), g.signed_unit(), g.signed_unit()};
        const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        if (n > 0.1 && n <= 1) return {v.x / n, v.y / n, v.z / n};
    }
}

struct input_family {
    const char* name;
    double dt;
    std::vector<step> in;
};
/// Typical IMU steps (|w| up to a few rad/s, dt = 1/200 s), moderate and large
/// angles up to the kernel's bound |h| <= 2^20, a negative step.
std::vector<input_family> accuracy_families(splitmix64& g) {
    std::vector<input_family> fs = {{"IMU, unit q", 1.0 / 200, {}},
                                    {"IMU, q in [-1,1)^4", 1.0 / 200, {}},
                                    {"h up to 8", 1.0, {}},
                                    {"h 2^-30 .. 2^20", 1.0, {}},
                                    {"dt = -0.37", -0.37, {}}};
    for (int i = 0; i < 2000; ++i) {
        const f::vec3 imu{5 * g.signed_unit(), 5 * g.signed_unit(), 5 * g.signed_unit()};
        fs[0].in.push_back({f::normalize(random_quat(g)), imu});
        fs[1].in.push_back({random_quat(g), {5 * g.signed_unit(), 5 * g.signed_unit(), 5 * g.signed_unit()}});
        const f::vec3 d = random_direction(g);
        const double m = g.uniform(0, 16), big = g.log_uniform(-29, 21);
        fs[2].in.push_back({random_quat(g), {m * d.x, m * d.y, m * d.z}});
        fs[3].in.push_back({random_quat(g), {big * d.x, big * d.y, big * d.z}});
        fs[4].in.push_back({random_quat(g), {3 * g.signed_unit(), 3 * g.signed_unit(), 3 * g.signed_unit()}});
    }
    return fs;
}

// "As accurate as the libm loop", on the same inputs:
// (a) portable path: every element whose kernel sin h and cos h are libm's,
//     bit for bit, is the libm loop's result bit for bit (propagate.hpp: only
//     sin and cos differ, the rest is the scalar's operations in its order).
// (b) every path: the batch's worst and median error against MPFR exceed the
//     libm loop's by at most kAsAccurateTol = 1.5 (u of |q|). Derivation, to
//     first order: both sin/cos are within 1 ulp of the exact value
//     (fast_batch_sincos_test asserts it for both), so on one element they
//     are equal or adjacent doubles: |dc|, |ds| <= ulp <= u (|sin|, |cos| <=
//     1). The operations after them are the same on both sides (a), or on
//     the FMA paths fewer roundings in the product (4, 3, 2, 1 per term
//     against 4, 4, 3, 2). p = [c, (dt/2)(s/h) w] moves by at most
//     sqrt(dc^2 + ds^2) <= sqrt(2) u (the factor (dt/2)|w|/h is 1), and
//     |q (.) dp| = |q||dp|: an element's error moves by at most sqrt(2) <
//     1.5, and so do the worst and the median (order statistics move by no
//     more than the largest per-element move).
constexpr double kAsAccurateTol = 1.5;

TEST_P(PropagateOnEachIsa, WithinBudgetAgainstTheClosedFormAndAsAccurateAsTheLibmLoop) {
    splitmix64 g{quatref::test::test_seed()};
    for (const input_family& fam : accuracy_families(g)) {
        const std::vector<f::quat> got = run_batch(fam.in, fam.dt);
        // (a): the kernel's sin and cos at the scalar's h (the families are in
        // the safe range, where the scalar's |w| is sqrt(n2)).
        const std::size_t n = fam.in.size();
        std::vector<double> h(n), ks(n), kc(n);
        for (std::size_t i = 0; i < n; ++i) {
            const f::vec3& w = fam.in[i].w;
            h[i] = std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z) * fam.dt / 2;
        }
        probe_of(GetParam())(n, h.data(), ks.data(), kc.data());
        std::size_t differ = 0;
        std::vector<double> eb, el;
        for (std::size_t i = 0; i < n; ++i) {
            const ref::quat<M> x = exact_step(fam.in[i], fam.dt);
            const f::quat lib = f::propagate(fam.in[i].q, fam.in[i].w, fam.dt);
            const bool same_trig = same_bits(ks[i], std::sin(h[i])) && same_bits(kc[i], std::cos(h[i]));
            differ += !same_trig;
            if (!fused() && same_trig) {
                EXPECT_TRUE(same_bits(got[i], lib)) << "element " << i << ": " << str(fam.in[i], fam.dt);
            }
            eb.push_back(normwise_error(got[i], x, fam.in[i].q)), el.push_back(normwise_error(lib, x, fam.in[i].q));
            const double bud = budget(fam.in[i], fam.dt);
            EXPECT_LE(eb.back(), bud) << "element " << i << ": " << str(fam.in[i], fam.dt) << " -> " << str(got[i]);
            EXPECT_LE(el.back(), bud) << "scalar, element " << i << ": " << str(fam.in[i], fam.dt);
        }
        const stats sb = stats_of(eb), sl = stats_of(el);
        std::printf("[ propag.  ] %-8s %-18s n %4zu | batch worst %8.4f median %6.4f | libm loop worst %8.4f median "
                    "%6.4f | sin/cos differ %4.1f%%\n",
                    b::isa_name(GetParam()), fam.name, sb.n, sb.worst, sb.median, sl.worst, sl.median,
                    100.0 * static_cast<double>(differ) / static_cast<double>(n));
        EXPECT_LE(sb.worst, sl.worst + kAsAccurateTol) << fam.name;
        EXPECT_LE(sb.median, sl.median + kAsAccurateTol) << fam.name;
    }
}

/// Inputs outside the kernel's range, mixed into chunks: the scalar fallback
/// computes them (and their chunk), so they are the scalar result bitwise.
std::vector<step> fallback_edges() {
    const double big = 0x1p600, sub = std::numeric_limits<double>::denorm_min();
    return {
        {{0.5, 0.5, 0.5, 0.5}, {big, 0, 0}},                   // |w|^2 overflows the safe range
        {{1, 0, 0, 0}, {0x1p449, 0x1p449, 0}},                 // n2 = 2^899: in range, but h = 2^448.5 dt
        {{0.1, -0.7, 0.2, 0.3}, {3.0e6, 0, 0}},                // h = 1.5e6 dt > 2^20 for dt = 1
        {{1e308, 1e308, -1e308, 0}, {0.3, 0.2, 0.1}},          // |q| sum above 2^1022
        {{0.9, 0.1, 0.1, 0.1}, {0x1p-460, 0x1p-460, 0x1p-461}},  // tiny rate via the scaled path (n2 < 2^-900)
        {{sub, sub, 0, -sub}, {0.1, 0.2, 0.3}},                // subnormal q (accepted; underflowing products)
        {{0, 0, 0, 0}, {1, 2, 3}},                             // zero q: valid, the result is zero
    };
}
/// Whether the lane itself is out of the kernel's range for this dt (its chunk
/// must then take the fallback): the conditions of propagate.hpp.
bool outside_kernel(const step& s, double dt) {
    const double n2 = s.w.x * s.w.x + s.w.y * s.w.y + s.w.z * s.w.z;
    const double qs = std::fabs(s.q.w) + std::fabs(s.q.x) + std::fabs(s.q.y) + std::fabs(s.q.z);
    if (!(qs <= 0x1p1022)) return true;
    if (n2 < 0x1p-900) return !(std::fabs(dt) <= 0x1p400);
    return !(n2 <= 0x1p900 && std::fabs(std::sqrt(n2) * dt / 2) <= 0x1p20);
}

TEST_P(PropagateOnEachIsa, MatchesTheScalarFunctionAtEveryLengthWithEdgesMixedIn) {
    splitmix64 g{quatref::test::test_seed()};
    const auto edges = fallback_edges();
    for (double dt : {1.0 / 200, 1.0, -0.37, 3.0}) {
        for (std::size_t n = 0; n <= 3 * 8 + 1; ++n) {
            std::vector<step> in;
            for (std::size_t i = 0; i < n; ++i) {
                const step r{random_quat(g), {4 * g.signed_unit(), 4 * g.signed_unit(), 4 * g.signed_unit()}};
                in.push_back(i % 7 == 3 ? edges[(i / 7 + n) % edges.size()] : r);
            }
            const std::vector<f::quat> got = run_batch(in, dt);
            for (std::size_t i = 0; i < n; ++i) {
                const f::quat want = f::propagate(in[i].q, in[i].w, dt);
                if (outside_kernel(in[i], dt))
                    EXPECT_TRUE(same_bits(got[i], want)) << "fallback lane " << i << ": " << str(in[i], dt) << ": "
                                                         << str(got[i]) << " != " << str(want);
                else
                    EXPECT_TRUE(close_to_scalar(got[i], want, in[i], dt, i)) << "n = " << n;
            }
        }
    }
}

TEST_P(PropagateOnEachIsa, ZeroAndTinyRates) {
    // |w| from 1e-300 to 1e-8 and 0, dt = 1/200 and 1: h < 2^-27, where cos h
    // and sinc h are exactly 1 (as the scalar's; propagate.hpp), so
    // p = [1, (dt/2) w] exactly as the scalar's p. On the portable path the
    // product is the scalar's, operation for operation: bitwise equal. With
    // FMA only the product's roundings differ: at most 4.03125 u |q||p| each.
    // At w = 0, p = [1, 0, 0, 0] and every path returns q itself. All within
    // budget against the closed form.
    splitmix64 g{quatref::test::test_seed()};
    for (double dt : {1.0 / 200, 1.0}) {
        std::vector<step> in;
        for (int i = 0; i < 200; ++i) {
            const double m = i % 10 == 0 ? 0 : std::pow(10.0, -g.uniform(8, 300));
            const f::vec3 d = random_direction(g);
            in.push_back({random_quat(g), {m * d.x, m * d.y, m * d.z}});
        }
        const std::vector<f::quat> got = run_batch(in, dt);
        for (std::size_t i = 0; i < in.size(); ++i) {
            const f::quat want = f::propagate(in[i].q, in[i].w, dt);
            EXPECT_LE(normwise_error(got[i], exact_step(in[i], dt), in[i].q), budget(in[i], dt)) << str(in[i], dt);
            const bool zero = in[i].w.x == 0 && in[i].w.y == 0 && in[i].w.z == 0;
            if (zero) {
                EXPECT_TRUE(got[i].w == in[i].q.w && got[i].x == in[i].q.x && got[i].y == in[i].q.y &&
                            got[i].z == in[i].q.z)
                    << i << ": " << str(got[i]);
            } else if (!fused()) {
                EXPECT_TRUE(same_bits(got[i], want)) << i << ": " << str(in[i], dt) << ": " << str(got[i]) << " != "
                                                     << str(want);
            } else {
                const double qn = std::sqrt(in[i].q.w * in[i].q.w + in[i].q.x * in[i].q.x + in[i].q.y * in[i].q.y +
                                            in[i].q.z * in[i].q.z);
                // Both products within 4.03125 u |q||p| of the exact q (.) p, with |p| =
                // sqrt(1 + |dt w/2|^2) < 1 + 2^-56 (|w| <= 1e-8, dt <= 1); qn's and tol's
                // own roundings 6u relative, second-order terms O(u) relative; the
                // underflowing products' 2^-1075 each (q's non-zero components are
                // multiples of 2^-52, so the tolerance is above 2^-102): all inside the
                // factor 1 + 2^-50.
                const double tol = 2 * 4.03125 * u * qn * (1 + 0x1p-50);
                EXPECT_LE(std::fabs(got[i].w - want.w), tol) << i;
                EXPECT_LE(std::fabs(got[i].x - want.x), tol) << i;
                EXPECT_LE(std::fabs(got[i].y - want.y), tol) << i;
                EXPECT_LE(std::fabs(got[i].z - want.z), tol) << i;
            }
        }
    }
}

TEST_P(PropagateOnEachIsa, NearTheBoundAndBeyondIt) {
    // dt = 2, so h = |w| exactly (sqrt(n2) * 2 / 2). Up to 2^20 the kernel
    // computes (within budget against MPFR; the sin/cos test covers its
    // accuracy there); just above, the lane takes the fallback: bitwise the
    // scalar's.
    splitmix64 g{quatref::test::test_seed()};
    const double dt = 2;
    std::vector<step> in;
    for (int i = 0; i < 64; ++i) {
        const double h = i % 2 ? g.uniform(0x1p20 - 1000, 0x1p20) : g.uniform(0x1p20 * (1 + 0x1p-40), 0x1p21);
        in.push_back({random_quat(g), {h, 0, 0}});
    }
    in.push_back({{1, 2, 3, 4}, {0x1p20, 0, 0}});  // exactly at the bound: accepted
    const std::vector<f::quat> got = run_batch(in, dt);
    for (std::size_t i = 0; i < in.size(); ++i) {
        const f::quat want = f::propagate(in[i].q, in[i].w, dt);
        if (in[i].w.x > 0x1p20) {
            EXPECT_TRUE(same_bits(got[i], want)) << i << ": " << str(in[i], dt);
        } else {
            EXPECT_LE(normwise_error(got[i], exact_step(in[i], dt), in[i].q), budget(in[i], dt)) << str(in[i], dt);
            EXPECT_TRUE(close_to_scalar(got[i], want, in[i], dt, i));
        }
    }
}

TEST_P(PropagateOnEachIsa, InPlace) {
    splitmix64 g{quatref::test::test_seed()};
    std::vector<step> in;
    const auto edges = fallback_edges();
    for (std::size_t i = 0; i < 37; ++i)
        in.push_back(i % 9 == 4 ? edges[i % edges.size()]
                                : step{random_quat(g), {g.signed_unit(), g.signed_unit(), g.signed_unit()}});
    soa a(in);
    b::propagate(in.size(), a.q(), a.w(), 0.01, a.q());
    for (std::size_t i = 0; i < in.size(); ++i) {
        const f::quat got{a.qw[i], a.qx[i], a.qy[i], a.qz[i]};
        EXPECT_TRUE(close_to_scalar(got, f::propagate(in[i].q, in[i].w, 0.01), in[i], 0.01, i));
    }
}

TEST_P(PropagateOnEachIsa, RefusesInvalidInputNamingTheElement) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    struct bad_case {
        std::size_t index;
        step s;
        double dt;
    };
    const bad_case cases[] = {
        {17, {{1, 0, 0, 0}, {inf, 0, 0}}, 0.01},  {5, {{nan, 0, 0, 1}, {0.1, 0.2, 0.3}}, 0.01},
        {20, {{1, 0, 0, 0}, {0, -inf, 0}}, 0.01}, {0, {{1, 0, 0, 0}, {0.1, 0.2, 0.3}}, nan},
        {0, {{1, 0, 0, 0}, {0, 0, 0}}, -inf},
    };
    for (const bad_case& c : cases) {
        const std::size_t n = 21;
        std::vector<step> in(n, step{{0.5, 0.5, -0.5, 0.5}, {0.3, -0.2, 0.1}});
        in[c.index] = c.s;
        soa a(in);
        quat_out o(n, 12345.0);
        try {
            b::propagate(n, a.q(), a.w(), c.dt, o.view());
            ADD_FAILURE() << "no exception for element " << c.index;
        } catch (const f::invalid_input& e) {
            const std::string want = "batch::propagate: element " + std::to_string(c.index) + ": propagate:";
            EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
        }
        // batch.hpp: the elements before the offending one's chunk (of at most 8) are written.
        for (std::size_t i = 0; i < c.index / 8 * 8; ++i)
            EXPECT_TRUE(close_to_scalar(o.at(i), f::propagate(in[i].q, in[i].w, c.dt), in[i], c.dt, i));
    }
}

/// The batch call as a subject of `quatref check`: one element per call (the
/// padded tail chunk, so the SIMD path with the input in lane 0).
struct batch_adapter {
    static constexpr const char* name = "fast-batch";
    static std::string version() { return "batch"; }
    static quatref::vec::convention_spec convention() { return {}; }
    static quatref::vec::quat_d propagate(const quatref::vec::quat_d& q, const quatref::vec::vec3_d& w, double dt) {
        const std::vector<f::quat> r = run_batch({step{{q.w, q.x, q.y, q.z}, {w.x, w.y, w.z}}}, dt);
        return {r[0].w, r[0].x, r[0].y, r[0].z};
    }
};

TEST_P(PropagateOnEachIsa, PassesTheGoldenVectors) {
    const auto file = std::filesystem::path(QUATREF_SOURCE_DIR) / "vectors" / "kinematics.json";
    auto batch = quatref::vec::make_static_subject<batch_adapter>();
    const quatref::vec::check_report rb = quatref::vec::run_check(*batch, {file});
    auto scalar = quatref::vec::make_builtin_subject("fast");
    const quatref::vec::check_report rs = quatref::vec::run_check(*scalar, {file});
    long run = 0;
    for (const auto& [key, by_flag] : rb.cells) {
        if (key.rfind("propagate", 0) != 0) continue;
        const quatref::vec::cell& c = by_flag.at("*");
        const quatref::vec::cell& s = rs.cells.at(key).at("*");
        run += c.run;
        EXPECT_EQ(c.failed, 0) << key;
        EXPECT_EQ(c.not_available, 0) << key;
        std::printf("[ vectors  ] %-8s %s: %ld tests, batch worst %.4f median %.4f | scalar worst %.4f median %.4f\n",
                    b::isa_name(GetParam()), key.c_str(), c.run, c.worst, c.median(), s.worst, s.median());
        EXPECT_LE(c.worst, s.worst + kAsAccurateTol) << key;
        EXPECT_LE(c.median(), s.median() + kAsAccurateTol) << key;
    }
    EXPECT_GT(run, 200);
    for (const auto& fl : rb.failures)
        if (fl.what.rfind("propagate", 0) == 0) ADD_FAILURE() << fl.id << ": " << fl.what << " " << fl.inputs;
}

INSTANTIATE_TEST_SUITE_P(Isa, PropagateOnEachIsa,
                         ::testing::Values(b::isa::portable, b::isa::avx2_fma, b::isa::avx512),
                         [](const auto& info) { return std::string(b::isa_name(info.param)); });

}  // namespace
