// The MPFR oracle shared by the reference generator, the MPFR runtime test and the accuracy
// benchmark: correctly rounded reference values and errors in ulps of the correctly rounded
// result. Tooling only (links -lmpfr -lgmp); never included by the library.
#pragma once

#include <mpfr.h>

#include <cmath>
#include <limits>
#include <string_view>

namespace cxform_mpfr {

enum class fn { sin, cos, tan, asin, acos, atan, atan2, sqrt };

inline constexpr std::string_view name(fn f) {
    constexpr std::string_view n[] = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sqrt"};
    return n[static_cast<int>(f)];
}

template <class T>
void set(mpfr_t r, T x) {
    if constexpr (sizeof(T) > sizeof(double)) mpfr_set_ld(r, x, MPFR_RNDN);
    else mpfr_set_d(r, static_cast<double>(x), MPFR_RNDN);
}

// r = w exactly (r must hold 192 bits) for a cxform::detail::wide_float-like w: limbs m[0..2]
// (most significant first), exponent e, sign neg; the value (-1)^neg m 2^(e - 191).
template <class W>
void set_wide(mpfr_t r, const W& w) {
    mpz_t z;
    mpz_init(z);
    for (int i = 0; i < 3; ++i) {
        mpz_mul_2exp(z, z, 64);
        mpz_add_ui(z, z, static_cast<unsigned long>(w.m[i]));
    }
    mpfr_set_z_2exp(r, z, w.e - 191, MPFR_RNDN);
    mpz_clear(z);
    if (w.neg) mpfr_neg(r, r, MPFR_RNDN);
}

// f(x[, y]) rounded once to r's precision (x, y exact, held at `prec` bits); for atan2, x and y
// are the point: atan2(y, x). Returns MPFR's ternary value (the sign of r - exact).
template <class T>
int eval(fn f, mpfr_t r, T x, T y = T(0), int prec = 256) {
    mpfr_t a, b;
    mpfr_inits2(prec, a, b, static_cast<mpfr_ptr>(nullptr));
    set(a, x);
    set(b, y);
    int t = 0;
    switch (f) {
        case fn::sin: t = mpfr_sin(r, a, MPFR_RNDN); break;
        case fn::cos: t = mpfr_cos(r, a, MPFR_RNDN); break;
        case fn::tan: t = mpfr_tan(r, a, MPFR_RNDN); break;
        case fn::asin: t = mpfr_asin(r, a, MPFR_RNDN); break;
        case fn::acos: t = mpfr_acos(r, a, MPFR_RNDN); break;
        case fn::atan: t = mpfr_atan(r, a, MPFR_RNDN); break;
        case fn::atan2: t = mpfr_atan2(r, b, a, MPFR_RNDN); break;  // (x, y) -> atan2(y, x)
        case fn::sqrt: t = mpfr_sqrt(r, a, MPFR_RNDN); break;
    }
    mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
    return t;
}

// Rounds to T's precision and range: r holds T's precision and was computed (rounded once) with
// ternary t under T's exponent range (set by the caller); subnormal results are rounded once
// more, correctly, from the ternary (mpfr_subnormalize). One rounding of the exact value, never
// two: a 256-bit intermediate rounded again would misround a value within 2^-256 of a midpoint
// (atan2(3 2^-149, 2) = 3 2^-150 (1 - 2^-299...), a subnormal float midpoint, is one).
template <class T>
T to_type(mpfr_t r, int t) {
    t = mpfr_check_range(r, t, MPFR_RNDN);
    mpfr_subnormalize(r, t, MPFR_RNDN);
    if constexpr (sizeof(T) > sizeof(double)) return mpfr_get_ld(r, MPFR_RNDN);
    else return static_cast<T>(mpfr_get_d(r, MPFR_RNDN));
}

// T's exponent range for MPFR while it lives (subnormals included via mpfr_subnormalize).
template <class T>
struct type_range {
    mpfr_exp_t old_emin = mpfr_get_emin(), old_emax = mpfr_get_emax();
    type_range() {
        mpfr_set_emin(std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits + 1);
        mpfr_set_emax(std::numeric_limits<T>::max_exponent);
    }
    ~type_range() {
        mpfr_set_emin(old_emin);
        mpfr_set_emax(old_emax);
    }
    type_range(const type_range&) = delete;
    type_range& operator=(const type_range&) = delete;
};

// The correctly rounded T value of f (with T's subnormal range: mpfr_subnormalize).
template <class T>
T correctly_rounded(fn f, T x, T y = T(0)) {
    mpfr_t r;
    mpfr_init2(r, std::numeric_limits<T>::digits);
    T out;
    {
        const type_range<T> range;
        out = to_type<T>(r, eval(f, r, x, y));
    }
    mpfr_clear(r);
    return out;
}

// sin, cos or tan of an angle of x units, u units to the turn (360: degrees, 1: turns), correctly
// rounded to T with T's subnormal range: MPFR's sinu/cosu/tanu (sin(2 pi x / u)), which take
// the unit as it is, so no radian conversion enters the reference. A pole of tan gives +-inf.
enum class unit_fn { sin, cos, tan };
template <class T>
T correctly_rounded_unit(unit_fn f, T x, unsigned long u) {
    mpfr_t a, r;
    mpfr_init2(a, 256);
    mpfr_init2(r, std::numeric_limits<T>::digits);
    set(a, x);
    T out;
    {
        const type_range<T> range;
        const int t = f == unit_fn::sin ? mpfr_sinu(r, a, u, MPFR_RNDN)
                    : f == unit_fn::cos ? mpfr_cosu(r, a, u, MPFR_RNDN)
                                        : mpfr_tanu(r, a, u, MPFR_RNDN);
        out = to_type<T>(r, t);
    }
    mpfr_clears(a, r, static_cast<mpfr_ptr>(nullptr));
    return out;
}

// |got - exact| in ulps of T at the exact value (ulp = 2^(e - p + 1), e = exponent of the
// correctly rounded result; subnormal floor). NaN/inf mismatches give +inf; equal NaNs give 0.
template <class T>
double ulp_error(fn f, T got, T x, T y = T(0)) {
    const T cr = correctly_rounded(f, x, y);
    if (std::isnan(cr) || std::isnan(got)) return std::isnan(cr) && std::isnan(got) ? 0.0 : INFINITY;
    if (std::isinf(cr) || std::isinf(got)) return cr == got ? 0.0 : INFINITY;
    mpfr_t e, g, d;
    mpfr_inits2(256, e, g, d, static_cast<mpfr_ptr>(nullptr));
    eval(f, e, x, y);
    set(g, got);
    mpfr_sub(d, g, e, MPFR_RNDN);
    mpfr_abs(d, d, MPFR_RNDN);
    int ex = 0;
    if (cr != T(0)) std::frexp(cr, &ex);
    ex -= 1;  // 2^ex <= |cr| < 2^(ex+1)
    constexpr int p = std::numeric_limits<T>::digits;
    constexpr int emin = std::numeric_limits<T>::min_exponent - 1;
    if (cr == T(0) || ex < emin) ex = emin;
    mpfr_mul_2si(d, d, -(ex - p + 1), MPFR_RNDN);
    const double r = mpfr_get_d(d, MPFR_RNDN);
    mpfr_clears(e, g, d, static_cast<mpfr_ptr>(nullptr));
    return r;
}

}  // namespace cxform_mpfr
