// Helpers shared by the runtime tests of the transforms (scale, projection, reflection, rotation,
// axis_angle): one definition each. Everything here is inline or a template: every tests/*.cpp
// joins the one executable cxform_tests.
#pragma once

#include "runtime_input.hpp"

#include <cxform/mat.hpp>
#include <cxform/vec.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>

#include <sys/wait.h>
#include <unistd.h>

namespace cxform_test {

/// True when f() kills the process that runs it (a forked child): how a checked precondition
/// with the default handler (__builtin_trap) is observed. POSIX only (fork/waitpid).
template <class F>
bool dies(F f) {
    const pid_t pid = fork();
    if (pid == 0) {
        f();
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFSIGNALED(status);
}

/// What a violated precondition does in this build: with checks on (the default; the Debug legs)
/// the default handler traps, so f() dies; with checks off (NDEBUG: the Release leg) nothing is
/// checked and f() returns with a meaningless result, never crashing. True when f() behaves so.
template <class F>
bool violates_precondition(F f) {
    return dies(f) == (CXFORM_DETAIL_CHECKS != 0);
}

/// A random unit vector: N Gaussian components (one fresh std::normal_distribution<double> per
/// call, drawn in component order, each laundered through opaque), normalised by cxform (what a
/// user would pass); draws again while try_normalize rejects the vector.
template <class T, std::size_t N>
cxform::vec<T, N> random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    for (;;) {
        cxform::vec<T, N> v{};
        for (auto& e : v) e = opaque(static_cast<T>(g(rng)));
        if (auto n = cxform::try_normalize(v)) return *n;
    }
}

/// The book's S(n, k) = I + (k − 1) n nᵀ, evaluated in long double from the same n and k
/// (the independent reference for scale, projection S(n, 0) and reflection S(n, −1)).
template <class T, std::size_t N>
cxform::mat<long double, N, N> reference_scale(const cxform::vec<T, N>& n, T k) {
    cxform::mat<long double, N, N> m{};
    for (std::size_t i = 0; i < N; ++i)
        for (std::size_t j = 0; j < N; ++j)
            m[i][j] = (i == j ? 1.0L : 0.0L) +
                      (static_cast<long double>(k) - 1.0L) * static_cast<long double>(n[i]) *
                          static_cast<long double>(n[j]);
    return m;
}

/// Largest |a_ij − b_ij| over the entries, in units of T's epsilon (b: a long-double reference).
template <class T, std::size_t N>
long double max_error_eps(const cxform::mat<T, N, N>& a, const cxform::mat<long double, N, N>& b) {
    long double worst = 0;
    for (std::size_t i = 0; i < N; ++i)
        for (std::size_t j = 0; j < N; ++j)
            worst = std::fmax(worst, std::fabs(static_cast<long double>(a[i][j]) - b[i][j]));
    return worst / static_cast<long double>(std::numeric_limits<T>::epsilon());
}

}  // namespace cxform_test
