#include <quatref/properties/inputs.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>

namespace quatref::prop {

std::string hex(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", x);
    return buf;
}

std::string hex_and_decimal(double x) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return hex(x) + " /*" + std::string(buf, r.ptr) + "*/";
}

void showValue(const quat_in& q, std::ostream& os) {
    os << "quat{w " << hex_and_decimal(q.w) << ", x " << hex_and_decimal(q.x) << ", y " << hex_and_decimal(q.y)
       << ", z " << hex_and_decimal(q.z) << "}";
}
void showValue(const vec_in& v, std::ostream& os) {
    os << "vec{" << hex_and_decimal(v.x) << ", " << hex_and_decimal(v.y) << ", " << hex_and_decimal(v.z) << "}";
}
void showValue(const mat_in& m, std::ostream& os) {
    os << "mat{";
    for (int r = 0; r < 3; ++r) {
        os << (r ? "; " : "");
        for (int c = 0; c < 3; ++c) os << (c ? ", " : "") << hex(m.m[r][c]);
    }
    os << "}";
}
void showValue(const scalar_in& s, std::ostream& os) { os << hex_and_decimal(s.v); }

}  // namespace quatref::prop
