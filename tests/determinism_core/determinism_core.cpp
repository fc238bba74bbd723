// Core products evaluated in constant expressions and again at run time on laundered inputs:
// every result must have the same bits. Exit status 0 when all match.
#include <cxform/mat.hpp>
#include <cxform/vec.hpp>

#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "../determinism/digest.hpp"

namespace {
using namespace cxform;
constexpr std::size_t count = 256;

// A constexpr LCG: inputs in (-8, 8) with full 53-bit mantissas, no literal table.
constexpr double uniform(std::uint64_t& s) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * 0x1p-49 - 8.0;
}
template <std::size_t R, std::size_t C>
constexpr mat<double, R, C> random_mat(std::uint64_t& s) {
    mat<double, R, C> m{};
    for (auto& row : m.rows)
        for (auto& e : row) e = uniform(s);
    return m;
}
template <std::size_t N>
constexpr vec<double, N> random_vec(std::uint64_t& s) {
    vec<double, N> v{};
    for (auto& e : v) e = uniform(s);
    return v;
}

struct inputs {
    mat3d a, b;
    mat4d c;
    vec3d v, w;
    vec4d u;
};
constexpr std::array<inputs, count> make_inputs() {
    std::array<inputs, count> in{};
    std::uint64_t s = 42;
    for (auto& x : in) {
        x.a = random_mat<3, 3>(s);
        x.b = random_mat<3, 3>(s);
        x.c = random_mat<4, 4>(s);
        x.v = random_vec<3>(s);
        x.w = random_vec<3>(s);
        x.u = random_vec<4>(s);
    }
    return in;
}

struct outputs {
    vec3d vm, mv, cr;
    mat3d mm, inv;
    vec4d um;
    double det3, det4;
};
// Not inlined into the loop: a separate function, as a user's would be, which is where GCC's SLP
// vectorizer packs the products (and, without -ffp-contract=off, fuses them).
[[gnu::noinline]] constexpr outputs compute(const inputs& x) {
    return {x.v * x.a, x.a * x.v, cross(x.v, x.w), x.a * x.b, inverse(x.a), x.u * x.c,
            determinant(x.a), determinant(x.c)};
}
constexpr std::array<outputs, count> make_outputs() {
    std::array<outputs, count> out{};
    constexpr auto in = make_inputs();
    for (std::size_t i = 0; i < count; ++i) out[i] = compute(in[i]);
    return out;
}

constexpr auto compile_time = make_outputs();
constexpr auto compile_time_inputs = make_inputs();

std::size_t mismatches = 0;
void same(double a, double b) {
    mismatches += std::bit_cast<std::uint64_t>(a) != std::bit_cast<std::uint64_t>(b) ? 1 : 0;
}
template <std::size_t N>
void same(const vec<double, N>& a, const vec<double, N>& b) {
    for (std::size_t i = 0; i < N; ++i) same(a[i], b[i]);
}
template <std::size_t N>
void same(const mat<double, N, N>& a, const mat<double, N, N>& b) {
    for (std::size_t i = 0; i < N; ++i) same(a[i], b[i]);
}
}  // namespace

int main() {
    // The digest of the compile-time outputs' bits: equal digests from different compilers and
    // targets mean identical values there too (tools/flag-matrix.sh).
    cxform_test::digest d;
    static_assert(sizeof(outputs) == sizeof(double) * (3 * 3 + 9 * 2 + 4 + 2), "no padding");
    const auto* bytes = reinterpret_cast<const unsigned char*>(&compile_time);
    for (std::size_t k = 0; k < sizeof(compile_time); k += sizeof(double)) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, bytes + k, sizeof bits);  // one double's bits, whatever the byte order
        d.add(bits, 8);
    }
    std::printf("digest of the compile-time outputs: %016llx\n", static_cast<unsigned long long>(d.h));
    for (std::size_t i = 0; i < count; ++i) {
        // Launder the inputs: the run-time computation cannot be folded.
        volatile inputs laundered_storage{};
        const_cast<inputs&>(laundered_storage) = compile_time_inputs[i];
        const inputs x = const_cast<const inputs&>(laundered_storage);
        const outputs r = compute(x);
        const outputs& c = compile_time[i];
        same(r.vm, c.vm);
        same(r.mv, c.mv);
        same(r.cr, c.cr);
        same(r.mm, c.mm);
        same(r.inv, c.inv);
        same(r.um, c.um);
        same(r.det3, c.det3);
        same(r.det4, c.det4);
    }
    std::printf("core determinism (%s): %zu of %zu values differ\n", CXFORM_DETERMINISM_FLAGS, mismatches,
                count * (3 * 3 + 9 * 2 + 4 + 2));
    return mismatches == 0 ? 0 : 1;
}
