#include "euler_judge.hpp"

#include <quatref/vectors/euler_metric.hpp>
#include <quatref/reference/algebra.hpp>
#include <quatref/reference/euler.hpp>

#include <cmath>

namespace quatref::audit {

const char* name_of(euler_failure f) {
    switch (f) {
        case euler_failure::non_finite: return "non_finite";
        case euler_failure::rotation: return "rotation";
        case euler_failure::range_convention: return "range_convention";
        case euler_failure::angles: return "angles";
    }
    return "?";
}

double euler_rotation_error(const std::string& sequence, const std::vector<double>& q, const std::vector<double>& angles,
                            bool single) {
    using namespace quatref::ref;
    using mp = vec::measure_real;
    for (double x : angles)
        if (!std::isfinite(x)) return INFINITY;
    const quat<mp> qc = from_euler(parse_euler_sequence(sequence), vec3<mp>{mp(angles[0]), mp(angles[1]), mp(angles[2])});
    const quat<mp> qx{mp(q[0]), mp(q[1]), mp(q[2]), mp(q[3])};
    // Angle of qx* qc, normalised by |qx| (qc is unit): 2 atan2(|v|, |w|) needs no normalisation.
    const quat<mp> d = hamilton(conjugate(qx), qc);
    const mp rot = mp(2) * atan2(sqrt(d.x * d.x + d.y * d.y + d.z * d.z), mp(abs(d.w)));
    return static_cast<double>(rot * pow(mp(2), single ? 24 : 53));
}

euler_failure judge_euler_failure(const std::string& sequence, const std::vector<double>& q,
                                  const std::vector<double>& angles, double budget, bool single,
                                  const euler_function* fn) {
    for (double x : angles)
        if (!std::isfinite(x)) return euler_failure::non_finite;
    if (!(euler_rotation_error(sequence, q, angles, single) <= budget)) return euler_failure::rotation;
    if (fn && !fn->canonical_ranges) {
        // Slack: a few ulps of 2 pi (a library's pi or its wrap may round the other way).
        const double slack = single ? 2e-6 : 4e-15;
        bool inside = true;
        for (int k = 0; k < 3; ++k)
            inside = inside && angles[k] >= fn->ranges[k].first - slack && angles[k] <= fn->ranges[k].second + slack;
        if (inside) return euler_failure::range_convention;
    }
    return euler_failure::angles;
}

}  // namespace quatref::audit
