// Compile-time and run-time bits of the orientation kernels are the same with FMA contraction
// forced (-O2 -march=haswell -ffp-contract=fast): 512 quaternion pairs through to_matrix, slerp,
// the product, to_quat(to_matrix(q)) and to_euler, evaluated once in a constant expression and once on laundered (volatile) inputs.
#include <cxform/euler.hpp>
#include <cxform/perspective.hpp>
#include <cxform/quat.hpp>

#include <array>
#include <cstdio>
#include <cstring>

using namespace cxform;

namespace {
constexpr quatd make(int i) {
    const double a = (i % 16 - 8) / 8.0 + 0.01, b = (i / 16 % 16 - 8) / 8.0 + 0.02, c = (i / 256 - 8) / 8.0 + 0.03;
    const double s = a * a + b * b + c * c, d = 1.0 + s;  // evaluated at compile time only
    return {(1.0 - s) / d, (2.0 * a) / d, (2.0 * b) / d, (2.0 * c) / d};
}
constexpr int n = 512;
constexpr auto inputs = [] {
    std::array<quatd, 4096> r{};
    for (int i = 0; i < 4096; ++i) r[static_cast<std::size_t>(i)] = make(i);
    return r;
}();
quatd load(int i) {
    const auto& q = inputs[static_cast<std::size_t>(i)];
    volatile double w = q.w, x = q.x, y = q.y, z = q.z;
    return {w, x, y, z};
}
struct row {
    mat3d m;
    quatd s, p, back;
    double e[3];
    mat4d clip;
};
constexpr row compute(const quatd& q, const quatd& p, double t) {
    const auto e = to_euler<intrinsic_zyx>(q);
    return {to_matrix(q), slerp(q, p, t), q * p, to_quat(to_matrix(q)),
            {e.first.radians(), e.second.radians(), e.third.radians()},
            perspective(radians(0.5 + t), 1.0 + t, 0.1 + t, 100.0, direct3d)};
}
constexpr auto expected = [] {
    std::array<row, n> r{};
    for (int i = 0; i < n; ++i) r[static_cast<std::size_t>(i)] = compute(make(i), make(4095 - i), i / 512.0);
    return r;
}();
template <class A>
bool same(const A& a, const A& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;  // padding-free members only
}
}  // namespace

int main() {
    int bad = 0;
    for (int i = 0; i < n; ++i) {
        volatile double vt = i / 512.0;
        const row r = compute(load(i), load(4095 - i), vt);
        const row& c = expected[static_cast<std::size_t>(i)];
        if (!(same(r.m, c.m) && same(r.s, c.s) && same(r.p, c.p) && same(r.back, c.back) && same(r.e, c.e) &&
              same(r.clip, c.clip)))
            ++bad;
    }
    std::printf("orientation determinism (%s): %d of %d rows differ\n", CXFORM_DETERMINISM_FLAGS, bad, n);
    return bad == 0 ? 0 : 1;
}
