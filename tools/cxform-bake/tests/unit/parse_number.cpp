// cxform-bake's number reader against the compiler's own reading of the same literals, built
// twice: with std::from_chars where the library has it, and with CXFORM_BAKE_NO_FROM_CHARS (the
// strtof/strtod path libc++ 14 takes), so both paths are tested on every build.
#include "evaluate.hpp"  // first: it sets CXFORM_ASSERT_HANDLER

#include <cstdio>
#include <cstring>
#include <random>
#include <string>

namespace cxform_bake {
[[noreturn]] void precondition_failed(const char* name) noexcept {
    std::fprintf(stderr, "precondition %s\n", name);
    std::abort();
}
}  // namespace cxform_bake

namespace {

int failures = 0;

template <class T>
void same(const char* text, T expected) {
    T got{};
    try {
        got = cxform_bake::parse_number<T>(text, 0);
    } catch (const cxform_bake::input_error& e) {
        std::printf("FAIL %s: %s\n", text, e.what());
        ++failures;
        return;
    }
    if (std::memcmp(&got, &expected, sizeof got) != 0) {
        std::printf("FAIL %s: read %a, the compiler reads %a\n", text, static_cast<double>(got),
                    static_cast<double>(expected));
        ++failures;
    }
}

template <class T>
void rejected(const char* text, const char* expect) {
    try {
        (void)cxform_bake::parse_number<T>(text, 0);
        std::printf("FAIL %s: accepted\n", text);
        ++failures;
    } catch (const cxform_bake::input_error& e) {
        if (!std::strstr(e.what(), expect)) {
            std::printf("FAIL %s: '%s' does not say '%s'\n", text, e.what(), expect);
            ++failures;
        }
    }
}

}  // namespace

#define SAME_F(lit) same<float>(#lit, lit##f)
#define SAME_D(lit) same<double>(#lit, lit)

int main() {
    SAME_F(0.1); SAME_F(0.3); SAME_F(0.6); SAME_F(0.8); SAME_F(1.0); SAME_F(1e-40); SAME_F(1.4e-45);
    SAME_F(3.4028235e38); SAME_F(1.17549435e-38); SAME_F(0.8660254);
    // Just above the halfway point between 1 and the next float: reading via double first
    // would round to the tie and then to even (1.0); correct rounding goes up.
    SAME_F(1.00000005960464477539062501);
    SAME_F(1.00000005960464477539062499);
    SAME_F(123456789012345678901234567890.0);
    SAME_D(0.1); SAME_D(0.3); SAME_D(4.9e-324); SAME_D(2.2250738585072011e-308);
    SAME_D(1.7976931348623157e308); SAME_D(0.1e-307);
    // A halfway case of double (2^53 + 1): ties to even.
    SAME_D(9007199254740993.0);
    SAME_D(9007199254740993.00000000000000000000000001);
    same<float>("+2.5", 2.5f);
    same<double>("-0", -0.0);
    same<double>("1E3", 1000.0);
    rejected<float>("1e39", "out of range for float");
    rejected<float>("3.4028236e38", "out of range");
    rejected<double>("1e309", "out of range for double");
    for (const char* bad : {"1-5", "1e-999-5", "+-1", "++1", "0x1p3", "inf", "nan", " 1", "1 ", "1e", ".", "", "1.5f", "1..2", "e5"})
        rejected<double>(bad, "malformed");
#if defined(__cpp_lib_to_chars)
    // Random decimals: both readers agree (this build's reader against std::from_chars).
    std::mt19937_64 rng(15);
    char buf[64];
    for (int i = 0; i < 200000; ++i) {
        const unsigned long long m = rng() >> (rng() % 64);
        const int e = static_cast<int>(rng() % 90) - 60;
        const int digits = static_cast<int>(rng() % 20);
        std::snprintf(buf, sizeof buf, "%llu.%0*llue%d", m, digits, rng() % 1000000007ull, e);
        float f{};
        double d{};
        const auto rf = std::from_chars(buf, buf + std::strlen(buf), f);
        const auto rd = std::from_chars(buf, buf + std::strlen(buf), d);
        if (rf.ec == std::errc() && std::isfinite(f) && f != 0) same<float>(buf, f);
        if (rd.ec == std::errc() && std::isfinite(d) && d != 0) same<double>(buf, d);
    }
#endif
    std::printf("%d failures\n", failures);
    return failures != 0;
}
