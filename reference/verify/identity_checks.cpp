// Identity checks at high precision, one instantiation per backend. Each bound
// is derived in reference/VERIFICATION.md (section "Bounds") in the standard
// model fl(x op y) = (x op y)(1 + d), |d| <= u, with u = epsilon/2 of the
// backend; KAPPA is the accuracy, in ulps, assumed of the backend's
// elementary functions and checked by the backend agreement rows.
#include "check_support.hpp"

namespace quatref::verify {
namespace {

using namespace detail;


template <class T>
struct case_inputs {
    quat<T> a, b, c;     // general quaternions, components in [-1, 1)
    quat<T> q, p;        // unit quaternions
    vec3<T> v, w;        // vectors, components in [-1, 1)
    vec3<T> l, m;        // unit vectors
    T alpha, beta, t, dt;
};

template <class T>
case_inputs<T> draw(splitmix64& g) {
    case_inputs<T> in;
    in.a = random_quat<T>(g);
    in.b = random_quat<T>(g);
    in.c = random_quat<T>(g);
    in.q = normalize(random_quat<T>(g));
    in.p = normalize(random_quat<T>(g));
    in.v = random_vec3<T>(g);
    in.w = random_vec3<T>(g);
    const vec3<T> l = random_vec3<T>(g), m = random_vec3<T>(g);
    in.l = (T(1) / length(l)) * l;
    in.m = (T(1) / length(m)) * m;
    in.alpha = pi<T>() * uniform_signed<T>(g);
    in.beta = pi<T>() * uniform_signed<T>(g);
    in.t = uniform_signed<T>(g);
    in.dt = (uniform_signed<T>(g) + T(1)) / T(2);
    return in;
}

/// Angles in the canonical ranges of s with |cos b| >= 1/4 (Tait-Bryan) or
/// |sin b| >= 1/4 (proper): away from gimbal lock, where the angles are unique
/// and their condition number is at most 4.
template <class T>
vec3<T> away_from_lock_angles(const euler_sequence& s, splitmix64& g) {
    using std::cos;
    using std::sin;
    const T a = pi<T>() * uniform_signed<T>(g), c = pi<T>() * uniform_signed<T>(g);
    for (;;) {
        const T t = uniform_signed<T>(g);
        const T b = s.proper() ? pi<T>() * (t + T(1)) / T(2) : pi<T>() * t / T(2);
        if (abs_(s.proper() ? sin(b) : cos(b)) >= T(1) / T(4)) return {a, b, c};
    }
}

template <class T>
std::vector<check> identity_checks(const options& opt, const std::string& be) {
    const T u = std::numeric_limits<T>::epsilon() / T(2);
    auto row = [&](const char* group, const char* name, const char* eqs, const char* unit, double bound) {
        return worst_ratio(group, name, eqs, be, unit, bound);
    };
    worst_ratio assoc_h = row("algebra", "(a.b).c = a.(b.c)", "5, 7", "u|a||b||c|", 24);
    worst_ratio assoc_s = row("algebra", "(axb)xc = ax(bxc)", "6, 7", "u|a||b||c|", 24);
    worst_ratio dist_h = row("algebra", "a.(b+c) = a.b+a.c, (b+c).a = b.a+c.a", "4, 5, 7", "u|a|(|b|+|c|)", 10);
    worst_ratio dist_s = row("algebra", "ax(b+c) = axb+axc, (b+c)xa = bxa+cxa", "4, 6, 7", "u|a|(|b|+|c|)", 10);
    worst_ratio swap = row("algebra", "a.b = bxa (bitwise)", "5, 6", "u|a||b|", 0);
    worst_ratio conj = row("algebra", "(a.b)* = b*.a* (bitwise)", "5, 8", "u|a||b|", 0);
    worst_ratio normmul = row("algebra", "|a.b| = |a||b|", "5, 10", "u|a||b|", 18);
    worst_ratio inv = row("algebra", "q.q^-1 = q^-1.q = 1", "5, 9", "u", 9);
    worst_ratio eq11 = row("algebra", "q.q* = [|q|^2, 0]", "8, 11", "u|q|^2", 8);
    worst_ratio rot_mat = row("rotation", "q.[0,v].q^-1 = R(q) v", "18, 20", "u|v|", 48);
    worst_ratio compose_mat = row("rotation", "R(q.p) = R(q) R(p)", "15, 20", "u", 96);
    worst_ratio passive_t = row("rotation", "A(q) (eq. 19) = R(q)^T", "19, 20", "u", 24);
    worst_ratio orth = row("rotation", "R(q)^T R(q) = I", "20", "u", 48);
    worst_ratio shuster_comp = row("rotation", "A(qxp) = A(q) A(p)", "6, 19", "u", 96);
    worst_ratio cover = row("rotation", "R(-q) = R(q) (bitwise)", "sec.3.4", "u", 0);
    worst_ratio axis_rt = row("rotation", "axis-angle -> q -> axis-angle", "14", "u", 32);
    worst_ratio rodrigues = row("rotation", "Rodrigues (13) = product (15)", "12, 13, 15", "u", 48);
    worst_ratio shepperd = row("matrix", "Shepperd(R(q)) = +-q", "19-22", "u", 256);
    worst_ratio nearest = row("matrix", "polar+Shepperd = Davenport (perturbed R)", "21, 22", "u", 512);
    worst_ratio errq = row("rotation", "q x p^-1 = p^-1 . q (bitwise)", "23", "u|q||p^-1|", 0);
    worst_ratio errq_angle = row("rotation", "angle(dq) = angle_between(p, q)", "23", "u (rad)", 64);
    worst_ratio rv_rt = row("exp-log", "rotation vector -> q -> rotation vector", "-", "u", 48);
    worst_ratio explog = row("exp-log", "exp(log q) = q", "-", "u|q|", 96);
    worst_ratio slerp0 = row("exp-log", "slerp(a, b, 0) = a/|a| (bitwise)", "-", "u", 0);
    worst_ratio slerp1 = row("exp-log", "slerp(a, b, 1) = +-b", "-", "u", 96);
    worst_ratio slerph = row("exp-log", "slerp(a, b, 1/2) = (a+b')/|a+b'|", "-", "u", 96);
    worst_ratio angle = row("exp-log", "angle_between = |rotvec(p*.q)|", "-", "u (rad)", 64);
    worst_ratio kin = row("kinematics", "Omega(w) q = Xi(q) [0,w]", "24, 25", "u|q||w|", 8);
    worst_ratio prop = row("kinematics", "Omega-bar q = q.exp([0, w dt/2])", "26, 27", "u|q|", 48);
    worst_ratio propnorm = row("kinematics", "|Omega-bar q| = |q|", "26, 27", "u|q|", 32);
    worst_ratio euler_q = row("euler", "q -> Euler angles -> +-q (24 sequences)", "sec.5", "u", 64);
    worst_ratio euler_a = row("euler", "angles -> q -> angles (24 sequences)", "sec.5", "u (rad)", 1024);
    worst_ratio euler_m = row("euler", "R(from_euler) = R_i R_j R_k (24 sequences)", "sec.5, 20", "u", 256);
    worst_ratio euler_e = row("euler", "angles of q = angles of R(q)'s entries", "sec.5, 20", "u (rad)", 1024);
    worst_ratio gibbs = row("parameters", "q -> Rodrigues g -> +-q", "sec.5", "u", 16);
    worst_ratio gibbs_c = row("parameters", "g(q.p) = compose(g(q), g(p))", "sec.5, 5", "u(1+|g|)", 512);
    worst_ratio mrp = row("parameters", "q -> MRP p -> +-q", "sec.5", "u", 24);
    worst_ratio mrp_s = row("parameters", "MRP shadow: q(p_s) = -q(p)", "sec.5", "u", 32);
    worst_ratio rates = row("parameters", "g', p' = chain rule of q' = q.[0,w]/2", "sec.5, 24", "u(1+|g|)^2|w|", 32);

    splitmix64 g(opt.seed);
    for (int k = 0; k < opt.cases; ++k) {
        const case_inputs<T> in = draw<T>(g);
        const auto &a = in.a, &b = in.b, &c = in.c, &q = in.q, &p = in.p;
        const T na = norm(a), nb = norm(b), nc = norm(c);

        assoc_h.add(max_diff(hamilton(hamilton(a, b), c), hamilton(a, hamilton(b, c))), u * na * nb * nc);
        assoc_s.add(max_diff(shuster(shuster(a, b), c), shuster(a, shuster(b, c))), u * na * nb * nc);
        const quat<T> bc = add(b, c);
        dist_h.add(std::max(max_diff(hamilton(a, bc), add(hamilton(a, b), hamilton(a, c))),
                            max_diff(hamilton(bc, a), add(hamilton(b, a), hamilton(c, a)))),
                   u * na * (nb + nc));
        dist_s.add(std::max(max_diff(shuster(a, bc), add(shuster(a, b), shuster(a, c))),
                            max_diff(shuster(bc, a), add(shuster(b, a), shuster(c, a)))),
                   u * na * (nb + nc));
        swap.add(max_diff(hamilton(a, b), shuster(b, a)), u * na * nb);
        conj.add(max_diff(conjugate(hamilton(a, b)), hamilton(conjugate(b), conjugate(a))), u * na * nb);
        normmul.add(abs_(norm(hamilton(a, b)) - na * nb), u * na * nb);
        const quat<T> ai = inverse(a), one = quat<T>::identity();
        inv.add(std::max(max_diff(hamilton(a, ai), one), max_diff(hamilton(ai, a), one)), u);
        eq11.add(max_diff(hamilton(a, conjugate(a)), quat<T>{squared_norm(a), T(0), T(0), T(0)}), u * na * na);

        const mat3<T> Rq = active_matrix(q), Rp = active_matrix(p);
        rot_mat.add(max_diff(rotate(q, in.v), Rq * in.v), u * length(in.v));
        compose_mat.add(max_diff(active_matrix(hamilton(q, p)), Rq * Rp), u);
        passive_t.add(max_diff(passive_matrix(q), transpose(Rq)), u);
        orth.add(max_diff(transpose(Rq) * Rq, identity3<T>()), u);
        shuster_comp.add(max_diff(passive_matrix(shuster(q, p)), passive_matrix(q) * passive_matrix(p)), u);
        cover.add(max_diff(active_matrix(negate(q)), Rq), u);

        const axis_angle<T> aa = to_axis_angle(q);
        axis_rt.add(max_diff(from_axis_angle(aa.axis, aa.angle), canonical(q)), u);
        rodrigues.add(max_diff(rodrigues_compose(in.alpha, in.l, in.beta, in.m),
                               hamilton(from_axis_angle(in.l, in.alpha), from_axis_angle(in.m, in.beta))),
                      u);

        shepperd.add(max_diff_up_to_sign(quaternion_from_active_matrix(Rq), q), u);
        mat3<T> M = Rq;  // a proper, non-orthogonal matrix: R(q) + 2^-10 E
        const T delta = T(1) / T(1024);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) M.m[i][j] += delta * uniform_signed<T>(g);
        nearest.add(max_diff_up_to_sign(quaternion_from_active_matrix(M), davenport_quaternion(M)), u);

        const quat<T> pi_ = inverse(p);
        errq.add(max_diff(error_quaternion(product_rule::shuster, q, p), hamilton(pi_, q)), u * norm(q) * norm(pi_));
        errq_angle.add(abs_(to_axis_angle(error_quaternion(product_rule::shuster, q, p)).angle - angle_between(p, q)), u);

        const vec3<T> r = to_rotation_vector(q);
        rv_rt.add(max_diff(to_rotation_vector(from_rotation_vector(r)), r), u);
        explog.add(max_diff(ref::exp(ref::log(a)), a), u * na);
        quat<T> bp = p;
        if (dot4(q, p) < T(0)) bp = negate(p);
        slerp0.add(max_diff(slerp(q, p, T(0)), normalize(q)), u);
        slerp1.add(max_diff(slerp(q, p, T(1)), bp), u);
        slerph.add(max_diff(slerp(q, p, T(1) / T(2)), normalize(add(q, bp))), u);
        angle.add(abs_(angle_between(p, q) - length(to_rotation_vector(hamilton(conjugate(p), q)))), u);

        kin.add(max_diff(derivative_eq24(a, in.w), derivative_eq25(a, in.w)), u * na * length(in.w));
        const quat<T> next = propagate(a, in.w, in.dt);
        prop.add(max_diff(next, hamilton(a, from_rotation_vector(in.dt * in.w))), u * na);
        propnorm.add(abs_(norm(next) - na), u * na);

        // CONVENTIONS.md §13, one sequence per case in turn (all 24 every 24 cases).
        const euler_sequence& es = all_euler_sequences()[static_cast<std::size_t>(k) % 24];
        euler_q.add(max_diff_up_to_sign(from_euler(es, to_euler(es, q)), q), u);
        const vec3<T> ang = away_from_lock_angles<T>(es, g);
        euler_a.add(max_diff(to_euler(es, from_euler(es, ang)), ang), u);
        euler_m.add(max_diff(active_matrix(from_euler(es, ang)), active_matrix_from_euler(es, ang)), u);
        euler_e.add(max_diff(euler_from_matrix_entries(es, active_matrix_from_euler(es, ang)),
                             to_euler(es, from_euler(es, ang))), u);
        // §14. g = v / q0 needs q0 away from 0: q0 >= 1/4 here (else skipped).
        if (abs_(q.w) >= T(1) / T(4)) {
            const vec3<T> gq = to_rodrigues(q);
            gibbs.add(max_diff_up_to_sign(from_rodrigues(gq), q), u);
            if (abs_(p.w) >= T(1) / T(4)) {
                const quat<T> qp = hamilton(q, p);
                if (abs_(qp.w) >= T(1) / T(4)) {
                    const vec3<T> gc = compose_rodrigues(gq, to_rodrigues(p));
                    gibbs_c.add(max_diff(gc, to_rodrigues(qp)), u * (T(1) + length(gc)));
                }
            }
            const quat<T> qd = scale(T(1) / T(2), hamilton(q, quat<T>::pure(in.w)));
            const vec3<T> gd = (T(1) / q.w) * qd.vec() - (qd.w / (q.w * q.w)) * q.vec();
            const T gs = T(1) + length(gq);
            rates.add(max_diff(rodrigues_rate(gq, in.w), gd), u * gs * gs * length(in.w));
        }
        const vec3<T> pq = to_mrp(q);
        mrp.add(max_diff_up_to_sign(from_mrp(pq), q), u);
        if (dot(pq, pq) > T(0)) mrp_s.add(max_diff(from_mrp(mrp_shadow(pq)), negate(from_mrp(pq))), u);
    }
    std::vector<check> out;
    for (const worst_ratio* w : {&assoc_h, &assoc_s, &dist_h, &dist_s, &swap, &conj, &normmul, &inv, &eq11,
                                 &rot_mat, &compose_mat, &passive_t, &orth, &shuster_comp, &cover, &axis_rt,
                                 &rodrigues, &errq, &errq_angle, &shepperd, &nearest, &rv_rt, &explog, &slerp0,
                                 &slerp1, &slerph, &angle, &kin, &prop, &propnorm, &euler_q, &euler_a, &euler_m,
                                 &euler_e, &gibbs, &gibbs_c, &mrp, &mrp_s, &rates})
        out.push_back(w->done());
    return out;
}

}  // namespace

std::vector<check> identity_checks_mpfr(const options& opt) { return identity_checks<mpfr_real>(opt, "mpfr"); }
std::vector<check> identity_checks_bin_float(const options& opt) {
    return identity_checks<bin_real>(opt, "cpp_bin_float");
}

}  // namespace quatref::verify
