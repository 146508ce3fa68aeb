// quatref properties — the values the generators draw: plain doubles, printed
// (in a counterexample) as exact hex floats with a decimal gloss, so that a
// failure can be pasted back into a test or a vector.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

namespace quatref::prop {

/// A quaternion input, scalar first (the canonical order of the vectors).
struct quat_in {
    double w = 0, x = 0, y = 0, z = 0;
};
struct vec_in {
    double x = 0, y = 0, z = 0;
};
/// A 3x3 matrix input, row-major.
struct mat_in {
    double m[3][3] = {};
};
/// A scalar input (time step, angle, interpolation parameter...).
struct scalar_in {
    double v = 0;
};

/// The exact value of x as a C99 hex float ("0x1.8p+1", "-0x0p+0", "inf", "nan").
std::string hex(double x);
/// hex(x) followed by its shortest-roundtrip decimal in a comment: "0x1.8p+1 /*3*/".
std::string hex_and_decimal(double x);

// RapidCheck prints a counterexample through these (found by argument-dependent lookup).
void showValue(const quat_in& q, std::ostream& os);
void showValue(const vec_in& v, std::ostream& os);
void showValue(const mat_in& m, std::ostream& os);
void showValue(const scalar_in& s, std::ostream& os);

}  // namespace quatref::prop
