#include <quatref/vectors/euler_metric.hpp>

#include <quatref/reference/euler.hpp>

#include <algorithm>
#include <cmath>

namespace quatref::vec {

double euler_error(const std::string& sequence, const std::vector<double>& got, const std::vector<measure_real>& exact,
                   double kappa, bool single) {
    using namespace quatref::ref;
    using mp = measure_real;
    for (double x : got)
        if (!std::isfinite(x)) return INFINITY;
    const euler_sequence s = parse_euler_sequence(sequence);
    const mp u = mp(1) / pow(mp(2), single ? 24 : 53);
    const mp p = pi<mp>(), two_pi = mp(2) * pi<mp>();
    const vec3<mp> c{mp(got[0]), mp(got[1]), mp(got[2])}, x{exact[0], exact[1], exact[2]};
    // The rotation: angle of R(x)^T R(c), from the unit quaternions of both.
    const quat<mp> qc = from_euler(s, c), qx = from_euler(s, x);
    const quat<mp> d = hamilton(conjugate(qx), qc);
    const mp rot = mp(2) * atan2(sqrt(d.x * d.x + d.y * d.y + d.z * d.z), mp(abs(d.w)));
    // The angles: a and c modulo 2 pi (pi and -pi are the same angle), b as is.
    auto mod_diff = [&](const mp& a, const mp& b) {
        mp r = fmod(mp(abs(mp(a - b))), two_pi);
        return std::min(r, mp(two_pi - r));
    };
    mp ang(0);
    if (std::isfinite(kappa))
        ang = std::max({mod_diff(c.x, x.x), mp(abs(mp(c.y - x.y))), mod_diff(c.z, x.z)}) / mp(kappa);
    // The ranges: a, c in [-pi, pi]; b in [-pi/2, pi/2] or [0, pi] (closed:
    // the double nearest pi is below pi, so either sign of it is in range).
    mp excess = std::max({mp(0), mp(abs(c.x) - p), mp(abs(c.z) - p)});
    if (s.proper()) excess = std::max({excess, mp(-c.y), mp(c.y - p)});
    else excess = std::max(excess, mp(abs(c.y) - p / mp(2)));
    return static_cast<double>(std::max({rot, ang, excess}) / u);
}

}  // namespace quatref::vec
