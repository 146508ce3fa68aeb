// quatref::fast — value types. Storage (documented, relied on by the batch
// API and the Eigen interop): quat is four doubles in the order w, x, y, z
// (scalar first, reference/CONVENTIONS.md); vec3 is x, y, z; mat3 is nine
// doubles row-major, m[r][c]. All are standard-layout aggregates.
#pragma once

#include <stdexcept>
#include <string>

namespace quatref::fast {

struct quat { double w, x, y, z; };
struct vec3 { double x, y, z; };
struct mat3 { double m[3][3]; };
struct axis_angle { vec3 axis; double angle; };

/// What the operations refuse, exactly where the golden vectors' results are
/// `invalid`: NaN or infinite inputs (to every operation with a domain), the
/// zero quaternion (no inverse, direction or rotation), a zero axis, a matrix
/// with det < 0 (a reflection) or det = 0. The polynomial operations (add,
/// subtract, scale, conjugate, product, squared_norm, norm, derivative) have no
/// domain and propagate NaN and infinity as IEEE arithmetic does.
class invalid_input : public std::domain_error {
public:
    using std::domain_error::domain_error;
};

}  // namespace quatref::fast
