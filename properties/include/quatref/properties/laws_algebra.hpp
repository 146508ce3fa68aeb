// quatref properties — algebra (eqs. 4-11): associativity and distributivity
// of the convention's product, the basis rules that tell Hamilton from
// Shuster, the commutator (which pairs commute, exactly), conjugate and
// inverse identities, norm multiplicativity.
//
// Tolerances (u = the implementation's unit roundoff; B_op = the operation's
// budget from vectors/README.md, which every implementation that passes the
// vectors meets; |.| the 2-norm): a product's computed components are within
// B_p u |x||y| of exact, so its error vector is within 2 B_p u |x||y|, and a
// component of any product is at most |x||y| (Cauchy-Schwarz). Each law's
// derivation is next to it. Inputs keep every partial result's scale in
// [2^-900, 2^900], so underflow adds at most ops.underflow() relatively.
#pragma once

#include "check.hpp"
#include "generators.hpp"
#include "law.hpp"

namespace quatref::prop::laws {

template <class Ops>
struct algebra : law_base<Ops> {
    using base = law_base<Ops>;
    using typename base::R;
    using typename base::W;
    using base::B;
    static W nrm(const quat_in& q) { return ref::norm(lift<W>(q)); }

    /// (ab)c = a(bc). fl(fl(ab) c) - (ab)c = e1 c + e2 with |e1| <= 2 B u |a||b|
    /// and |e2_i| <= B u |ab + e1||c|: per component (3B + 2B^2 u) u |a||b||c|;
    /// twice that for the difference of the two sides.
    static void product_associative(const Ops& ops) {
        const auto a = *gen::quaternion(-250, 250, 40).as("a"), b = *gen::quaternion(-250, 250, 40).as("b"), c = *gen::quaternion(-250, 250, 40).as("c");
        const auto A = lift<R>(a), Bq = lift<R>(b), C = lift<R>(c);
        const auto left = ops.product(ops.product(A, Bq), C), right = ops.product(A, ops.product(Bq, C));
        const W u = ops.u(), s = nrm(a) * nrm(b) * nrm(c), bp = B("product");
        const W tol = W(2) * (W(3) * bp + W(2) * bp * bp * u) * u * s + ops.underflow() * s;
        require_within("(a b) c against a (b c)", max_diff(widen<W>(left), widen<W>(right)), tol, u,
                       "2 (3 B_p + 2 B_p^2 u) u |a||b||c|", show(left) + " vs " + show(right));
    }

    /// a (b + c) = a b + a c and (b + c) a = b a + c a. Left: fl(b + c) = b + c + d,
    /// |d| <= u (|b| + |c|); a d + e with |e_i| <= B u |a| (|b| + |c|)(1 + u). Right:
    /// two products' B u |a||b|, B u |a||c|, and the sum's rounding u |a|(|b| + |c|)(1 + B u).
    /// Together (2 B + 2 + 2 B u) u |a| (|b| + |c|).
    static void product_distributive(const Ops& ops) {
        const auto a = *gen::quaternion(-250, 250, 40).as("a"), b = *gen::quaternion(-250, 250, 40).as("b");
        // c of b's magnitude or not, so that b + c may cancel or not.
        const auto c = *gen::quaternion(-250, 250, 40).as("c");
        const auto A = lift<R>(a), Bq = lift<R>(b), C = lift<R>(c);
        const W u = ops.u(), s = nrm(a) * (nrm(b) + nrm(c)), bp = B("product");
        const W tol = (W(2) * bp + W(2) + W(2) * bp * u) * u * s + ops.underflow() * s;
        const auto l1 = ops.product(A, ops.add(Bq, C)), r1 = ops.add(ops.product(A, Bq), ops.product(A, C));
        require_within("a (b + c) against a b + a c", max_diff(widen<W>(l1), widen<W>(r1)), tol, u,
                       "(2 B_p + 2 + 2 B_p u) u |a|(|b| + |c|)", show(l1) + " vs " + show(r1));
        const auto l2 = ops.product(ops.add(Bq, C), A), r2 = ops.add(ops.product(Bq, A), ops.product(C, A));
        require_within("(b + c) a against b a + c a", max_diff(widen<W>(l2), widen<W>(r2)), tol, u,
                       "(2 B_p + 2 + 2 B_p u) u |a|(|b| + |c|)", show(l2) + " vs " + show(r2));
    }

    /// a (.) b = b (x) a (eqs. 5, 6): the convention's product against the other
    /// one with the factors swapped, each within B_p u |a||b| per component.
    /// Only the reference has both products.
    static void products_mirror_each_other(const Ops& ops) {
        const auto a = *gen::quaternion(-250, 250, 40).as("a"), b = *gen::quaternion(-250, 250, 40).as("b");
        const auto A = lift<R>(a), Bq = lift<R>(b);
        const auto l = ops.product(A, Bq), r = ops.opposite_product(Bq, A);
        const W u = ops.u(), s = nrm(a) * nrm(b);
        require_within("product(a, b) against the other convention's product(b, a)", max_diff(widen<W>(l), widen<W>(r)),
                       W(2) * B("product") * u * s + ops.underflow() * s, u, "2 B_p u |a||b|", show(l) + " vs " + show(r));
    }

    /// Products of signed, power-of-two multiples of 1, i, j, k are exact
    /// (every component is one product of two powers of two, plus zeros), and
    /// follow the convention's table: Hamilton i j = k, Shuster i j = -k (eqs. 1, 6).
    static void product_basis_rules(const Ops& ops) {
        const int i = *rc::gen::inRange(0, 4).as("i"), j = *rc::gen::inRange(0, 4).as("j");
        const int lo = gen::range_bound(-500), hi = gen::range_bound(500) + 1;
        const int ea = *rc::gen::inRange(lo, hi).as("ea"), eb = *rc::gen::inRange(lo, hi).as("eb");
        const bool na = *rc::gen::arbitrary<bool>().as("na"), nb = *rc::gen::arbitrary<bool>().as("nb");
        double ca[4] = {0, 0, 0, 0}, cb[4] = {0, 0, 0, 0};
        ca[i] = std::ldexp(na ? -1.0 : 1.0, ea), cb[j] = std::ldexp(nb ? -1.0 : 1.0, eb);
        const quat_in a{ca[0], ca[1], ca[2], ca[3]}, b{cb[0], cb[1], cb[2], cb[3]};
        const auto got = ops.product(lift<R>(a), lift<R>(b));
        const auto A = lift<W>(a), Bw = lift<W>(b);
        const auto want = ops.convention().product == "shuster" ? ref::shuster(A, Bw) : ref::hamilton(A, Bw);
        require(max_diff(widen<W>(got), want) == W(0), "basis product e" + std::to_string(i) + " e" + std::to_string(j) + " in the " +
                    ops.convention().product + " convention: got " + show(got) + ", want " + show(want) + " exactly");
    }

    /// a b - b a = +-2 [0, vec a x vec b] (+ Hamilton, - Shuster): a pair commutes
    /// exactly when the vector parts are parallel. Each product is within
    /// B u |a||b| per component; the difference is formed exactly in the wide type.
    static void commutator(const Ops& ops) {
        const auto a = *gen::quaternion(-250, 250, 40).as("a");
        const int kind = *rc::gen::inRange(0, 3).as("kind");
        quat_in b = *gen::quaternion(-250, 250, 40).as("b");
        if (kind == 1) {  // a commuting partner: [s, 2^k vec a] (exactly parallel)
            const int k = *rc::gen::inRange(gen::range_bound(-100), gen::range_bound(100) + 1).as("k");
            // (in binary32 a subnormal component may round: b is then nearly
            // parallel; the law holds for any b, it is only less pointed)
            b = gen::to_input(quat_in{b.w, std::ldexp(a.x, k), std::ldexp(a.y, k), std::ldexp(a.z, k)});
        }
        const auto A = lift<R>(a), Bq = lift<R>(b);
        const quat<W> ab = widen<W>(ops.product(A, Bq)), ba = widen<W>(ops.product(Bq, A));
        const W sign = ops.convention().product == "shuster" ? W(-2) : W(2);
        const vec3<W> cr = sign * ref::cross(lift<W>(a).vec(), lift<W>(b).vec());
        const quat<W> want{W(0), cr.x, cr.y, cr.z};
        const W u = ops.u(), s = nrm(a) * nrm(b);
        const W tol = W(2) * B("product") * u * s + ops.underflow() * s;
        require_within("a b - b a against +-2 [0, vec a x vec b]", max_diff(ref::subtract(ab, ba), want), tol, u, "2 B_p u |a||b|",
                       show(ab) + " and " + show(ba));
    }

    /// (a b)* = b* a* (eq. 8; conjugation is exact): 2 B_p u |a||b|.
    static void conjugate_of_product(const Ops& ops) {
        const auto a = *gen::quaternion(-250, 250, 40).as("a"), b = *gen::quaternion(-250, 250, 40).as("b");
        const auto A = lift<R>(a), Bq = lift<R>(b);
        const auto l = ops.conjugate(ops.product(A, Bq)), r = ops.product(ops.conjugate(Bq), ops.conjugate(A));
        const W u = ops.u(), s = nrm(a) * nrm(b);
        require_within("(a b)* against b* a*", max_diff(widen<W>(l), widen<W>(r)), W(2) * B("product") * u * s + ops.underflow() * s,
                       u, "2 B_p u |a||b|", show(l) + " vs " + show(r));
    }

    /// q q^-1 = q^-1 q = 1 (eq. 9). inverse within B_i ulp per component, and an
    /// ulp is at most 2u relative: |q^-1~ - q^-1| <= 2 B_i u / |q|; then the
    /// product: (2 B_i + B_p (1 + 2 B_i u)) u per component.
    static void inverse_identity(const Ops& ops) {
        const auto q = *gen::quaternion(-400, 400, 40).as("q");
        const auto Q = lift<R>(q);
        const auto inv = ops.inverse(Q);
        const auto l = widen<W>(ops.product(Q, inv)), r = widen<W>(ops.product(inv, Q));
        const W u = ops.u(), bi = B("inverse"), bp = B("product");
        const W tol = (W(2) * bi + bp * (W(1) + W(2) * bi * u)) * u + ops.underflow();
        require_within("q q^-1 against 1", max_diff(l, quat<W>::identity()), tol, u, "(2 B_i + B_p (1 + 2 B_i u)) u", show(l));
        require_within("q^-1 q against 1", max_diff(r, quat<W>::identity()), tol, u, "(2 B_i + B_p (1 + 2 B_i u)) u", show(r));
    }

    /// q^-1 = q* / |q|^2 (eq. 9) with the implementation's own squared_norm:
    /// inverse 2 B_i u relative per component, squared_norm 2 B_s u relative,
    /// so (2 B_i + 2 B_s + 1) u |q_i| / |q|^2 (the 1 covers the products of the two).
    static void inverse_is_conjugate_over_squared_norm(const Ops& ops) {
        const auto q = *gen::quaternion(-400, 400, 40).as("q");
        const auto Q = lift<R>(q);
        const quat<W> inv = widen<W>(ops.inverse(Q));
        const W n2 = widen<W>(ops.squared_norm(Q)), u = ops.u();
        const quat<W> qw = lift<W>(q), want = ref::scale(W(1) / n2, ref::conjugate(qw));
        const W rel = W(2) * B("inverse") + W(2) * B("squared_norm") + W(1);
        for (int i = 0; i < 4; ++i) {
            const W tol = rel * u * abs_w(ref::component(want, i)) + ops.underflow() / nrm(q);
            require_within("inverse component " + std::to_string(i) + " against q* / squared_norm(q)",
                           abs_w(W(ref::component(inv, i) - ref::component(want, i))), tol, u,
                           "(2 B_i + 2 B_s + 1) u |q_i| / |q|^2", show(inv));
        }
    }

    /// |a b| = |a| |b| (eq. 10): |fl(ab)| = |a||b| (1 +- 2 B_p u), its norm within
    /// B_n ulp (2 B_n u relative), each of |a|, |b| too: (2 B_p + 6 B_n + 1) u |a||b|.
    static void norm_multiplicative(const Ops& ops) {
        const auto a = *gen::quaternion(-150, 150, 40).as("a"), b = *gen::quaternion(-150, 150, 40).as("b");
        const auto A = lift<R>(a), Bq = lift<R>(b);
        const W l = widen<W>(ops.norm(ops.product(A, Bq))), r = widen<W>(ops.norm(A)) * widen<W>(ops.norm(Bq));
        const W u = ops.u(), s = nrm(a) * nrm(b);
        const W tol = (W(2) * B("product") + W(6) * B("norm") + W(1)) * u * s + ops.underflow() * s;
        require_within("|a b| against |a| |b|", abs_w(W(l - r)), tol, u, "(2 B_p + 6 B_n + 1) u |a||b|",
                       show_real(ops.norm(ops.product(A, Bq))));
    }

    /// normalize(q) = q/|q| per component within B_n ulp, i.e. 2 B_n u |x_i|
    /// (an ulp is at most 2u relative), for q near the unit sphere (1 +- f 2^-k:
    /// where a "nearly unit already" shortcut breaks) and across the exponent range.
    static void normalize_is_q_over_norm(const Ops& ops) {
        const auto q = *rc::gen::oneOf(gen::near_unit_quaternion(), gen::quaternion(-400, 400, 40)).as("q");
        const quat<W> got = widen<W>(ops.normalize(lift<R>(q))), want = ref::normalize(lift<W>(q));
        const W u = ops.u(), rel = W(2) * B("normalize") * u;
        for (int i = 0; i < 4; ++i)
            require_within("normalize component " + std::to_string(i) + " against q/|q|",
                           abs_w(W(ref::component(got, i) - ref::component(want, i))),
                           rel * abs_w(ref::component(want, i)) + ops.underflow(), u, "2 B_n u |q_i|/|q|", show(got));
    }

    static void add_to(std::vector<law<Ops>>& v) {
        const std::string g = "algebra";
        v.push_back(make_law<Ops>("product_associative", g, {"product"}, 1, "(a b) c = a (b c) within 2 (3 B_p + 2 B_p^2 u) u |a||b||c|", product_associative));
        v.push_back(make_law<Ops>("product_distributive", g, {"product", "add"}, 1, "a (b + c) = a b + a c and (b + c) a = b a + c a", product_distributive));
        v.push_back(make_law<Ops>("product_basis_rules", g, {"product"}, 1, "1, i, j, k multiply exactly by the convention's table", product_basis_rules));
        v.push_back(make_law<Ops>("products_mirror_each_other", g, {"product", "opposite_product"}, 1, "a (.) b = b (x) a (the reference: both products)", products_mirror_each_other));
        v.back().reference_only = true;
        v.push_back(make_law<Ops>("commutator", g, {"product"}, 1, "a b - b a = +-2 [0, vec a x vec b]: commuting pairs are exactly the parallel ones", commutator));
        v.push_back(make_law<Ops>("conjugate_of_product", g, {"product", "conjugate"}, 1, "(a b)* = b* a*", conjugate_of_product));
        v.push_back(make_law<Ops>("inverse_identity", g, {"product", "inverse"}, 1, "q q^-1 = q^-1 q = 1", inverse_identity));
        v.push_back(make_law<Ops>("inverse_is_conjugate_over_squared_norm", g, {"inverse", "squared_norm"}, 1, "q^-1 = q* / |q|^2", inverse_is_conjugate_over_squared_norm));
        v.push_back(make_law<Ops>("normalize_is_q_over_norm", g, {"normalize"}, 1, "normalize(q) = q/|q|, near the unit sphere too", normalize_is_q_over_norm));
        v.push_back(make_law<Ops>("norm_multiplicative", g, {"product", "norm"}, 1, "|a b| = |a| |b|", norm_multiplicative));
    }
};

}  // namespace quatref::prop::laws
