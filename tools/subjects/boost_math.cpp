// The built-in subject "boost-math": Boost.Math's boost::math::quaternion<double>
// (boost/math/quaternion.hpp, Boost 1.74 on Debian 12), called as its users
// call it, through a static adapter that translates only argument layout:
// quaternion<double>(w, x, y, z) and R_component_1() .. R_component_4() (boost
// stores a, b, c, d = w, x, y, z: our canonical order). Results are never
// corrected.
//
// Convention: Hamilton product (boost's documentation: the quaternions are
// Hamilton's, i j = k, and operator* is their product). Boost has no rotation
// operations, so the sense is moot; declared active. Storage scalar first.
//
// The operations are those boost has a direct function or operator for:
//   add, subtract, scale    a + b, a - b, s * a
//   product                 a * b
//   conjugate               conj(q)
//   squared_norm            norm(q): boost's norm is the Cayley norm, real(q * conj(q)),
//                           i.e. the SQUARED Euclidean norm
//   norm                    abs(q): the Euclidean norm, scaled by sup(q) against overflow
//   inverse                 1.0 / q (operator/(T, quaternion): boost's quaternion division)
//   exp                     exp(q)
// Left out (boost has none): normalize (users write q / abs(q)), log, every
// rotation operation (axis-angle, rotate, matrices, rotation vectors,
// error_quaternion, derivative, propagate, slerp, angle_between). sup, l1,
// pow, sin, cos, the polar constructors (spherical, semipolar, ...) are not
// operations of the catalogue. Boost never throws: inputs the vectors call
// invalid get an answer, which the checker counts as failures.
#include "builtin_adapters.hpp"

#include <boost/math/quaternion.hpp>
#include <boost/version.hpp>

#include <string>

namespace quatref::vec {

namespace {

using bq = boost::math::quaternion<double>;

bq in(const quat_d& q) { return bq(q.w, q.x, q.y, q.z); }
quat_d out(const bq& q) { return {q.R_component_1(), q.R_component_2(), q.R_component_3(), q.R_component_4()}; }

struct boost_math_adapter {
    static constexpr const char* name = "boost-math";
    static std::string version() {
        return "Boost " + std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) +
               "." + std::to_string(BOOST_VERSION % 100) + " boost::math::quaternion<double>";
    }
    static convention_spec convention() { return {"hamilton", "scalar_first", "active"}; }

    static quat_d add(const quat_d& a, const quat_d& b) { return out(in(a) + in(b)); }
    static quat_d subtract(const quat_d& a, const quat_d& b) { return out(in(a) - in(b)); }
    static quat_d scale(double s, const quat_d& a) { return out(s * in(a)); }
    static quat_d product(const quat_d& a, const quat_d& b) { return out(in(a) * in(b)); }
    static quat_d conjugate(const quat_d& a) { return out(boost::math::conj(in(a))); }
    static double squared_norm(const quat_d& a) { return boost::math::norm(in(a)); }
    static double norm(const quat_d& a) { return boost::math::abs(in(a)); }
    static quat_d inverse(const quat_d& a) { return out(1.0 / in(a)); }
    static quat_d exp(const quat_d& a) { return out(boost::math::exp(in(a))); }
};

}  // namespace

std::unique_ptr<subject> make_boost_math_subject() { return make_static_subject<boost_math_adapter>(); }

}  // namespace quatref::vec
