// Run-time speed of cxform's math against glibc on the same inputs (Google Benchmark). Each
// pair (cxform, std) runs in the same process on the same array of 4096 inputs. The paired
// ratios, for every function and type, throughput and latency: bench/math/speed_pairs.sh.
#include <cxform/math.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

std::vector<double> inputs(double lo, double hi) {
    std::mt19937_64 g(42);
    std::uniform_real_distribution<double> d(lo, hi);
    std::vector<double> v(4096);
    for (auto& x : v) x = d(g);
    return v;
}

template <class F>
void run(benchmark::State& state, F f, double lo, double hi) {
    const auto v = inputs(lo, hi);
    for (auto _ : state) {
        double acc = 0;
        for (double x : v) acc += f(x);
        benchmark::DoNotOptimize(acc);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 4096);
}

#define CXFORM_PAIR(name, expr_cx, expr_std, lo, hi)                                            \
    void cx_##name(benchmark::State& s) { run(s, [](double x) { return expr_cx; }, lo, hi); } \
    void std_##name(benchmark::State& s) { run(s, [](double x) { return expr_std; }, lo, hi); } \
    BENCHMARK(cx_##name);                                                                      \
    BENCHMARK(std_##name);

CXFORM_PAIR(sin_pi, cxform::sin(x), std::sin(x), -3.14159, 3.14159)
CXFORM_PAIR(cos_pi, cxform::cos(x), std::cos(x), -3.14159, 3.14159)
CXFORM_PAIR(sin_1e5, cxform::sin(x), std::sin(x), -1e5, 1e5)
CXFORM_PAIR(sin_1e22, cxform::sin(x), std::sin(x), -1e22, 1e22)
CXFORM_PAIR(tan_pi, cxform::tan(x), std::tan(x), -3.14159, 3.14159)
CXFORM_PAIR(sqrt, cxform::sqrt(x), std::sqrt(x), 0, 1e6)
CXFORM_PAIR(atan2, cxform::atan2(x, 0.75), std::atan2(x, 0.75), -10, 10)
CXFORM_PAIR(asin, cxform::asin(x), std::asin(x), -1, 1)
CXFORM_PAIR(atan, cxform::atan(x), std::atan(x), -10, 10)
CXFORM_PAIR(sinf_pi, double(cxform::sin(float(x))), double(std::sin(float(x))), -3.14159, 3.14159)

}  // namespace

BENCHMARK_MAIN();
