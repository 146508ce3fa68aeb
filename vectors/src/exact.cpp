#include <quatref/vectors/exact.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace quatref::vec::exact {

namespace {

/// RAII holders for GMP integers and rationals.
struct integer {
    mpz_t v;
    integer() { mpz_init(v); }
    ~integer() { mpz_clear(v); }
    integer(const integer&) = delete;
    integer& operator=(const integer&) = delete;
};

/// floor(log2 a) for a rational a > 0, exactly: the bit lengths give it to
/// within one, a comparison decides.
long floor_log2(const mpz_t num, const mpz_t den) {
    long e = static_cast<long>(mpz_sizeinbase(num, 2)) - static_cast<long>(mpz_sizeinbase(den, 2));
    // a >= 2^e  <=>  num >= den 2^e
    integer lhs, rhs;
    mpz_set(lhs.v, num);
    mpz_set(rhs.v, den);
    if (e >= 0) mpz_mul_2exp(rhs.v, rhs.v, static_cast<mp_bitcnt_t>(e));
    else mpz_mul_2exp(lhs.v, lhs.v, static_cast<mp_bitcnt_t>(-e));
    return mpz_cmp(lhs.v, rhs.v) >= 0 ? e : e - 1;
}

/// floor(num 2^k / den) rounded to nearest, ties to even (k may be negative).
void round_scaled(mpz_t out, const mpz_t num, const mpz_t den, long k, const mpz_t scale10) {
    integer n, d, r;
    mpz_set(n.v, num);
    mpz_set(d.v, den);
    if (scale10) mpz_mul(n.v, n.v, scale10);
    if (k >= 0) mpz_mul_2exp(n.v, n.v, static_cast<mp_bitcnt_t>(k));
    else mpz_mul_2exp(d.v, d.v, static_cast<mp_bitcnt_t>(-k));
    mpz_fdiv_qr(out, r.v, n.v, d.v);
    mpz_mul_2exp(r.v, r.v, 1);  // compare 2 r with d
    const int c = mpz_cmp(r.v, d.v);
    if (c > 0 || (c == 0 && mpz_odd_p(out))) mpz_add_ui(out, out, 1);
}

}  // namespace

std::string integer_text(const mpz_t z) {
    char* text = mpz_get_str(nullptr, 10, z);
    std::string s(text);
    // Freed by GMP's own deallocator (whatever allocator GMP was given), with its size.
    void (*release)(void*, std::size_t) = nullptr;
    mp_get_memory_functions(nullptr, nullptr, &release);
    release(text, s.size() + 1);
    return s;
}

double round_rational(const mpq_t q, bool single) {
    const int sign = mpq_sgn(q);
    if (sign == 0) return 0.0;
    integer num;
    mpz_abs(num.v, mpq_numref(q));
    const mpz_srcptr den = mpq_denref(q);
    // The format: P significand bits, smallest normal exponent emin, largest emax.
    const long P = single ? 24 : 53, emin = single ? -126 : -1022, emax = single ? 127 : 1023;
    const long e = floor_log2(num.v, den);
    const long E = e < emin ? emin : e;  // below the normals the quantum stays 2^(emin - P + 1)
    if (E > emax) return sign > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    // m = round(|q| 2^(P - 1 - E)), an integer <= 2^P; the value is m 2^(E - P + 1).
    integer m;
    round_scaled(m.v, num.v, den, P - 1 - E, nullptr);
    const double mag = std::ldexp(mpz_get_d(m.v), static_cast<int>(E - P + 1));  // exact: m has <= P + 1 bits
    const double largest = single ? static_cast<double>(std::numeric_limits<float>::max()) : std::numeric_limits<double>::max();
    if (!(mag <= largest)) return sign > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    return sign > 0 ? mag : -mag;
}

namespace {
std::string scientific(bool negative, const std::string& digits, long exponent10) {
    char e[24];
    std::snprintf(e, sizeof e, "e%c%02ld", exponent10 < 0 ? '-' : '+', exponent10 < 0 ? -exponent10 : exponent10);
    return std::string(negative ? "-" : "") + digits.substr(0, 1) + "." + digits.substr(1) + e;
}
}  // namespace

std::string decimal_rational(const mpq_t q) {
    const int sign = mpq_sgn(q);
    if (sign == 0) return "0";
    integer num, ten_k, m, limit;
    mpz_abs(num.v, mpq_numref(q));
    const mpz_srcptr den = mpq_denref(q);
    // e10 = floor(log10 |q|): first from the binary exponent (within one), then
    // exactly by comparing |q| with 10^e10.
    const long e2 = floor_log2(num.v, den);
    long e10 = static_cast<long>(std::floor(static_cast<double>(e2) * 0.30102999566398119521));
    auto at_least_power = [&](long k) {  // |q| >= 10^k ?
        integer lhs, rhs, p;
        mpz_ui_pow_ui(p.v, 10, static_cast<unsigned long>(k < 0 ? -k : k));
        if (k >= 0) mpz_mul(rhs.v, den, p.v), mpz_set(lhs.v, num.v);
        else mpz_mul(lhs.v, num.v, p.v), mpz_set(rhs.v, den);
        return mpz_cmp(lhs.v, rhs.v) >= 0;
    };
    while (!at_least_power(e10)) --e10;
    while (at_least_power(e10 + 1)) ++e10;
    // m = round(|q| 10^(43 - e10)), 10^43 <= m <= 10^44.
    const long k = decimal_digits - 1 - e10;
    mpz_ui_pow_ui(ten_k.v, 10, static_cast<unsigned long>(k < 0 ? -k : k));
    if (k >= 0) {
        round_scaled(m.v, num.v, den, 0, ten_k.v);
    } else {
        integer d;
        mpz_mul(d.v, den, ten_k.v);
        round_scaled(m.v, num.v, d.v, 0, nullptr);
    }
    mpz_ui_pow_ui(limit.v, 10, decimal_digits);
    if (mpz_cmp(m.v, limit.v) == 0) {  // rounded up to the next power of ten
        mpz_tdiv_q_ui(m.v, m.v, 10);
        ++e10;
    }
    return scientific(sign < 0, integer_text(m.v), e10);
}

std::optional<double> round_enclosure(const mpfr_t lo, const mpfr_t hi, bool single) {
    const double a = single ? static_cast<double>(mpfr_get_flt(lo, MPFR_RNDN)) : mpfr_get_d(lo, MPFR_RNDN);
    const double b = single ? static_cast<double>(mpfr_get_flt(hi, MPFR_RNDN)) : mpfr_get_d(hi, MPFR_RNDN);
    // Equal as numbers and as signs: an interval around 0 (-0 and +0) is not one rounding.
    if (a != b || std::signbit(a) != std::signbit(b) || std::isnan(a)) return std::nullopt;
    return a;
}

namespace {
std::string decimal_of(const mpfr_t x) {
    mpfr_exp_t e = 0;
    char* s = mpfr_get_str(nullptr, &e, 10, decimal_digits, x, MPFR_RNDN);
    std::string digits(s);
    mpfr_free_str(s);
    const bool negative = !digits.empty() && digits[0] == '-';
    if (negative) digits.erase(0, 1);
    return scientific(negative, digits, static_cast<long>(e) - 1);
}
}  // namespace

std::optional<std::string> decimal_enclosure(const mpfr_t lo, const mpfr_t hi) {
    if (mpfr_sgn(lo) <= 0 && mpfr_sgn(hi) >= 0) return std::nullopt;
    std::string a = decimal_of(lo), b = decimal_of(hi);
    if (a != b) return std::nullopt;
    return a;
}

}  // namespace quatref::vec::exact
