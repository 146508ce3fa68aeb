#include <quatref/vectors/numbers.hpp>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cerrno>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace quatref::vec {

namespace {

constexpr std::uint64_t sign_bit = 1ull << 63;
constexpr std::uint64_t frac_mask = (1ull << 52) - 1;
constexpr const char* hex_digits = "0123456789abcdef";

// Decimal text of a non-negative integer, without the C library.
std::string decimal(std::uint64_t v) {
    char buf[24];
    char* end = buf + sizeof buf;
    char* p = end;
    do {
        *--p = static_cast<char>('0' + v % 10);
        v /= 10;
    } while (v != 0);
    return std::string(p, end);
}

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

bool equals_ignoring_case(std::string_view a, std::string_view lower) {
    if (a.size() != lower.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char c = a[i];
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
        if (c != lower[i]) return false;
    }
    return true;
}

double signed_inf(bool neg) {
    return neg ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
}

double signed_zero(bool neg) { return neg ? -0.0 : 0.0; }

}  // namespace

std::string format_hex(double x) {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const bool neg = (bits & sign_bit) != 0;
    const int biased = static_cast<int>((bits >> 52) & 0x7ff);
    std::uint64_t frac = bits & frac_mask;

    if (biased == 0x7ff) return frac != 0 ? "nan" : neg ? "-inf" : "inf";

    std::string out = neg ? "-" : "";
    if (biased == 0 && frac == 0) return out + "0x0p+0";

    out += biased == 0 ? "0x0" : "0x1";
    if (frac != 0) {
        out += '.';
        // 13 nibbles, most significant first, stopping once the rest is zero.
        for (int shift = 48; frac != 0; shift -= 4) {
            out += hex_digits[(frac >> shift) & 0xf];
            frac &= (1ull << shift) - 1;
        }
    }
    const int e = biased == 0 ? -1022 : biased - 1023;
    out += e < 0 ? "p-" : "p+";
    out += decimal(static_cast<std::uint64_t>(e < 0 ? -e : e));
    return out;
}

double parse_hex(const std::string& s) {
    auto fail = [&s]() -> double {
        throw std::invalid_argument("parse_hex: not a hexadecimal floating-point number: \"" + s + "\"");
    };
    const std::size_t n = s.size();
    std::size_t i = 0;
    bool neg = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
        neg = s[i] == '-';
        ++i;
    }
    const std::string_view rest(s.data() + i, n - i);
    if (equals_ignoring_case(rest, "inf") || equals_ignoring_case(rest, "infinity")) return signed_inf(neg);
    if (equals_ignoring_case(rest, "nan")) return std::numeric_limits<double>::quiet_NaN();

    if (n - i < 2 || s[i] != '0' || (s[i + 1] != 'x' && s[i + 1] != 'X')) return fail();
    i += 2;

    // The value is (m + t) * 2^(scale + exponent), 0 <= t < 1, with sticky == (t != 0).
    // Digits enter m while it has room (m < 2^60 before the shift); the later
    // ones only move the scale (before the point) and feed the sticky bit.
    std::uint64_t m = 0;
    bool sticky = false;
    std::int64_t scale = 0;
    bool any_digit = false;
    bool point = false;
    for (; i < n; ++i) {
        const char c = s[i];
        if (c == '.') {
            if (point) return fail();
            point = true;
            continue;
        }
        const int d = hex_value(c);
        if (d < 0) break;
        any_digit = true;
        if ((m >> 60) == 0) {
            m = m * 16 + static_cast<std::uint64_t>(d);
            if (point) scale -= 4;
        } else {
            if (d != 0) sticky = true;
            if (!point) scale += 4;
        }
    }
    if (!any_digit) return fail();

    if (i >= n || (s[i] != 'p' && s[i] != 'P')) return fail();
    ++i;
    bool exp_neg = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
        exp_neg = s[i] == '-';
        ++i;
    }
    if (i >= n) return fail();
    // Saturate: beyond 10^15 every exponent gives inf or zero whatever the digits.
    constexpr std::int64_t exp_cap = 1'000'000'000'000'000;
    std::int64_t exponent = 0;
    for (; i < n; ++i) {
        const char c = s[i];
        if (c < '0' || c > '9') return fail();
        if (exponent < exp_cap) exponent = exponent * 10 + (c - '0');
    }

    if (m == 0) return signed_zero(neg);

    const std::int64_t E = scale + (exp_neg ? -exponent : exponent);  // weight of m's last bit
    const int width = static_cast<int>(std::bit_width(m));
    const std::int64_t top = E + width - 1;  // floor(log2 |value|)
    if (top > 1023) return signed_inf(neg);

    // Weight of the result's last bit: 53 significant bits, or fewer below 2^-1022.
    std::int64_t target = std::max<std::int64_t>(top - 52, -1074);
    const std::int64_t shift = target - E;  // bits of m to drop
    std::uint64_t kept = 0;
    if (shift <= 0) {
        kept = m << -shift;  // exact (sticky is set only when m has > 60 bits, then shift > 0)
    } else if (shift > 64) {
        return signed_zero(neg);  // below a quarter of 2^-1074: rounds to zero
    } else {
        std::uint64_t rem = 0;
        std::uint64_t half = 0;
        if (shift == 64) {
            rem = m;
            half = 1ull << 63;
        } else {
            kept = m >> shift;
            rem = m & ((1ull << shift) - 1);
            half = 1ull << (shift - 1);
        }
        if (rem > half || (rem == half && (sticky || (kept & 1) != 0))) ++kept;
    }
    if (kept == (1ull << 53)) {  // rounding carried into a new binade
        kept >>= 1;
        ++target;
    }

    std::uint64_t bits = 0;
    if (kept < (1ull << 52)) {
        bits = kept;  // subnormal or zero (target == -1074)
    } else {
        const std::int64_t biased = target + 1075;
        if (biased >= 0x7ff) return signed_inf(neg);
        bits = (static_cast<std::uint64_t>(biased) << 52) | (kept & frac_mask);
    }
    if (neg) bits |= sign_bit;
    return std::bit_cast<double>(bits);
}

std::uint64_t fnv1a64(std::string_view bytes) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ull;
    }
    return h;
}

std::string test_id(std::string_view canonical_content) {
    const std::uint64_t h = fnv1a64(canonical_content);
    std::string out(16, '0');
    for (int i = 0; i < 16; ++i) out[static_cast<std::size_t>(i)] = hex_digits[(h >> (60 - 4 * i)) & 0xf];
    return out;
}

void write_file_atomically(const std::filesystem::path& p, std::string_view content) {
    static std::atomic<unsigned long long> counter{0};

    auto error = [&p](const std::string& what, int err) {
        return std::runtime_error("write_file_atomically: " + what + " \"" + p.string() +
                                  "\": " + std::generic_category().message(err));
    };

    const std::filesystem::path dir = p.parent_path();
    // Keep the temporary's name within NAME_MAX whatever the length of p's name.
    std::string stem = p.filename().string().substr(0, 200);

    std::filesystem::path tmp;
    int fd = -1;
    for (int attempt = 0; fd < 0; ++attempt) {
        tmp = dir / ("." + stem + ".tmp." + decimal(static_cast<std::uint64_t>(::getpid())) + "." +
                     decimal(counter.fetch_add(1)));
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0) {
            const int err = errno;
            if ((err == EEXIST || err == EINTR) && attempt < 100) continue;
            throw error("cannot create a temporary file for", err);
        }
    }

    auto abandon = [&](const std::string& what, int err) {
        if (fd >= 0) ::close(fd);
        ::unlink(tmp.c_str());
        return error(what, err);
    };

    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const std::size_t chunk = std::min<std::size_t>(left, std::size_t{1} << 30);
        const ::ssize_t w = ::write(fd, data, chunk);
        if (w < 0) {
            if (errno == EINTR) continue;
            throw abandon("cannot write", errno);
        }
        data += w;
        left -= static_cast<std::size_t>(w);
    }
    if (::fsync(fd) != 0) throw abandon("cannot fsync the temporary file for", errno);
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0) throw abandon("cannot close the temporary file for", errno);
    if (::rename(tmp.c_str(), p.c_str()) != 0) throw abandon("cannot rename the temporary file onto", errno);

    // Make the rename itself durable; p is already complete, so failures here are ignored.
    const std::filesystem::path d = dir.empty() ? std::filesystem::path(".") : dir;
    const int dfd = ::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)::fsync(dfd);
        ::close(dfd);
    }
}

double ulp_of(double x) {
    const auto bits = std::bit_cast<std::uint64_t>(x) & ~sign_bit;
    const int biased = static_cast<int>(bits >> 52);
    if (biased == 0x7ff) {
        return (bits & frac_mask) != 0 ? std::numeric_limits<double>::quiet_NaN()
                                       : std::numeric_limits<double>::infinity();
    }
    // Zero and subnormals share the exponent of the smallest normals.
    const int k = (biased == 0 ? -1022 : biased - 1023) - 52;  // -1074 ... 971
    const std::uint64_t r = k >= -1022 ? static_cast<std::uint64_t>(k + 1023) << 52 : 1ull << (k + 1074);
    return std::bit_cast<double>(r);
}

}  // namespace quatref::vec
