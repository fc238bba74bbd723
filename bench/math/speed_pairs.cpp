// Run-time speed of cxform's math against the C library (glibc), paired: every function, float
// and double, throughput and latency, cxform and glibc on the same 4096 inputs in the same
// process, in alternating order, 15 rounds; the figure of merit is the median over the rounds of
// the per-round ratio cxform/glibc (the machines are noisy; a ratio within one round is not).
//   throughput: f(x_i) stored for each input (independent calls);
//   latency:    a dependent chain, each call's argument x_i + r * 0 waiting for the last result r
//               (r * 0 is not folded: it is NaN for r = inf and -0 for r < 0).
// usage: math_speed_pairs [rounds]   (bench/math/speed_pairs.sh builds it with GCC and Clang)
// Prints a Markdown table: ns per call (medians) and the ratios.
#include <cxform/math.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <cstdlib>
#include <random>
#include <vector>

namespace {

constexpr std::size_t n_inputs = 4096;
constexpr std::size_t passes = 16;  // passes over the inputs per timed run

template <class T>
struct inputs {
    std::vector<T> x, y;  // y: atan2's first argument
};

template <class T>
inputs<T> make_inputs(double lo, double hi) {
    std::mt19937_64 g(42);
    std::uniform_real_distribution<double> d(lo, hi);
    inputs<T> in;
    for (std::size_t i = 0; i < n_inputs; ++i) {
        in.x.push_back(static_cast<T>(d(g)));
        in.y.push_back(static_cast<T>(d(g)));
    }
    return in;
}

volatile double sink;

// Seconds per call of one timed run: throughput (each result stored, no dependence between the
// calls) or latency. Not inlined, so that each function is timed by one copy of the loops
// whatever the order of the pair. Measured with Clang 14, both matter: inlined into measure's two
// orders, one copy of the latency loop kept the chain's value in a register and the other
// stored and reloaded it every call (a store-to-load forwarding on the chain, ~1.7 ns a call,
// for cxform only: the C library's loop was unrolled four times); and a sum of the results as
// the throughput loop's accumulator was spilled around every call for one side (5.7 against
// 3.2 ns a call) — the store to an array has no chain to spill.
template <class T, class F>
[[gnu::noinline]] double time_run(const inputs<T>& in, std::vector<T>& out, F f, bool latency) {
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t p = 0; p < passes; ++p) {
        if (latency) {
            T r = out[n_inputs - 1];
            for (std::size_t i = 0; i < n_inputs; ++i) r = f(in.y[i], in.x[i] + r * T(0));
            out[n_inputs - 1] = r;
        } else {
            for (std::size_t i = 0; i < n_inputs; ++i) out[i] = f(in.y[i], in.x[i]);
        }
    }
    const auto t1 = std::chrono::steady_clock::now();
    sink = static_cast<double>(out[0]) + static_cast<double>(out[n_inputs - 1]);
    return std::chrono::duration<double>(t1 - t0).count() / double(passes * n_inputs);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

struct pair_result {
    double cx_ns, std_ns, ratio;
};

template <class T, class FC, class FS>
pair_result measure(const inputs<T>& in, FC cx, FS libc, bool latency, int rounds) {
    std::vector<double> tc, ts, ratio;
    std::vector<T> out(n_inputs);
    time_run(in, out, cx, latency);  // warm up
    time_run(in, out, libc, latency);
    for (int r = 0; r < rounds; ++r) {
        double a, b;
        if (r % 2 == 0) {
            a = time_run(in, out, cx, latency);
            b = time_run(in, out, libc, latency);
        } else {
            b = time_run(in, out, libc, latency);
            a = time_run(in, out, cx, latency);
        }
        tc.push_back(a * 1e9);
        ts.push_back(b * 1e9);
        ratio.push_back(a / b);
    }
    return {median(tc), median(ts), median(ratio)};
}

template <class T, class FC, class FS>
void row(const char* fn, const char* range, double lo, double hi, FC cx, FS libc, int rounds) {
    const inputs<T> in = make_inputs<T>(lo, hi);
    const pair_result thr = measure(in, cx, libc, false, rounds);
    const pair_result lat = measure(in, cx, libc, true, rounds);
    std::printf("| %-6s | %-6s | %-10s | %6.2f | %6.2f | **%.2f** | %6.2f | %6.2f | **%.2f** |\n", fn,
                sizeof(T) == 4 ? "float" : "double", range, thr.cx_ns, thr.std_ns, thr.ratio, lat.cx_ns,
                lat.std_ns, lat.ratio);
    std::fflush(stdout);
}

template <class T>
void table(int rounds) {
    // The C library's function for T: std::sin(float) is sinf, std::sin(double) is sin.
#define CXFORM_ROW(fn, range, lo, hi)                                                              \
    row<T>(#fn, range, lo, hi, [](T, T x) { return cxform::fn(x); }, [](T, T x) { return std::fn(x); }, rounds)
    CXFORM_ROW(sin, "[-pi,pi]", -3.14159, 3.14159);
    CXFORM_ROW(cos, "[-pi,pi]", -3.14159, 3.14159);
    CXFORM_ROW(sin, "[-1e5,1e5]", -1e5, 1e5);
    CXFORM_ROW(tan, "[-pi,pi]", -3.14159, 3.14159);
    CXFORM_ROW(asin, "[-1,1]", -1, 1);
    CXFORM_ROW(acos, "[-1,1]", -1, 1);
    CXFORM_ROW(atan, "[-10,10]", -10, 10);
    CXFORM_ROW(sqrt, "[0,1e6]", 0, 1e6);
#undef CXFORM_ROW
    row<T>("atan2", "[-10,10]^2", -10, 10, [](T y, T x) { return cxform::atan2(y, x); },
           [](T y, T x) { return std::atan2(y, x); }, rounds);
}

}  // namespace

int main(int argc, char** argv) {
    const int rounds = argc > 1 ? std::atoi(argv[1]) : 15;
    std::printf("cxform vs the C library, %d inputs x %d passes per run, %d alternating rounds; "
                "medians (ns per call; ratio = cxform / C library, per round)\n\n",
                static_cast<int>(n_inputs), static_cast<int>(passes), rounds);
    std::printf("| fn | type | inputs | thr cxform | thr libc | thr ratio | lat cxform | lat libc | lat ratio |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    table<double>(rounds);
    table<float>(rounds);
}
