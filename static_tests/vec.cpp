// static_assert suite for <cxform/vec.hpp>.
#include <cxform/approx.hpp>
#include <cxform/vec.hpp>

#include <type_traits>

namespace {
using namespace cxform;

// Aggregate, structural-friendly value type with the documented spellings.
static_assert(std::is_aggregate_v<vec3d>);
static_assert(std::is_trivially_copyable_v<vec3d>);
static_assert(sizeof(vec3f) == 3 * sizeof(float));
static_assert(vec3d{1.0, 2.0, 3.0}[2] == 3.0);
static_assert(std::is_same_v<decltype(vec{1.0f, 2.0f}), vec2f>);

constexpr vec3d a{1.0, 2.0, 3.0};
constexpr vec3d b{-4.0, 0.5, 2.0};

static_assert(a + b == vec3d{-3.0, 2.5, 5.0});
static_assert(a - b == vec3d{5.0, 1.5, 1.0});
static_assert(-a == vec3d{-1.0, -2.0, -3.0});
static_assert(a * 2.0 == vec3d{2.0, 4.0, 6.0} && 2.0 * a == a * 2.0);
static_assert(a / 2.0 == vec3d{0.5, 1.0, 1.5});
static_assert(dot(a, b) == -4.0 + 1.0 + 6.0);

// Cross product: the right-handed basis and anti-commutativity (book, section 2.12).
static_assert(cross(vec3d{1, 0, 0}, vec3d{0, 1, 0}) == vec3d{0, 0, 1});
static_assert(cross(vec3d{0, 1, 0}, vec3d{0, 0, 1}) == vec3d{1, 0, 0});
static_assert(cross(a, b) == -cross(b, a));
static_assert(dot(cross(a, b), a) == 0.0 && dot(cross(a, b), b) == 0.0);
static_assert(cross(vec2d{1, 0}, vec2d{0, 1}) == 1.0);

// Length and normalisation: 3-4-5 and 2-3-6-7 are exact.
static_assert(length(vec3d{3.0, 4.0, 0.0}) == 5.0);
static_assert(length(vec3d{2.0, 3.0, 6.0}) == 7.0);
static_assert(normalize(vec3d{0.0, 0.0, -8.0}) == vec3d{0.0, 0.0, -1.0});
static_assert(!try_normalize(vec3d{0.0, 0.0, 0.0}).has_value());
static_assert(try_normalize(vec2d{3.0, 4.0}).value() == vec2d{0.6, 0.8});
static_assert(!try_normalize(vec2d{std::numeric_limits<double>::infinity(), 1.0}).has_value());
static_assert(!try_normalize(vec2d{std::numeric_limits<double>::quiet_NaN(), 1.0}).has_value());

// Mixed element types do not combine silently.
template <class A, class B>
concept addable = requires(A x, B y) { x + y; };
static_assert(addable<vec3d, vec3d> && !addable<vec3d, vec3f> && !addable<vec3d, vec2d>);

// Non-type template parameter (GCC 12 accepts floating-point class NTTPs; Clang 14 does not).
#if defined(__cpp_nontype_template_args) && __cpp_nontype_template_args >= 201911L
template <vec3d V>
constexpr double first = V[0];
static_assert(first<vec3d{4.0, 5.0, 6.0}> == 4.0);
#endif
}  // namespace

// Length and normalisation over the whole finite range: components whose squares would overflow
// or underflow are scaled by a power of two first (exact), so these are exact or within 1 ulp.
namespace {
using namespace cxform;
static_assert(length(vec3d{0x3p600, 0x4p600, 0.0}) == 0x5p600);
static_assert(length(vec2f{0x3p-80f, 0x4p-80f}) == 0x5p-80f);
static_assert(length(vec2d{std::numeric_limits<double>::max(), 0.0}) == std::numeric_limits<double>::max());
static_assert(normalize(vec3d{1e200, 0.0, 0.0}) == vec3d{1.0, 0.0, 0.0});
static_assert(normalize(vec2d{std::numeric_limits<double>::denorm_min(), 0.0}) == vec2d{1.0, 0.0});
static_assert(within_ulps(normalize(vec2d{0x3p-1050, 0x4p-1050}), vec2d{0.6, 0.8}, 1));
static_assert(try_normalize(vec3d{1e300, 1e300, 1e300}).has_value());
static_assert(within_ulps(try_normalize(vec3f{3e30f, 4e30f, 0.0f}).value(), vec3f{0.6f, 0.8f, 0.0f}, 1));

// unit_vec: the cardinal basis vectors; v = sum of v_i e_i, and e_i . e_j = [i == j].
static_assert(unit_vec<double, 3>(0) == vec3d{1, 0, 0} && unit_vec<double, 3>(2) == vec3d{0, 0, 1});
static_assert(unit_vec<float, 2>(1) == vec2f{0.0f, 1.0f});
static_assert(dot(unit_vec<int, 4>(1), unit_vec<int, 4>(1)) == 1 &&
              dot(unit_vec<int, 4>(1), unit_vec<int, 4>(3)) == 0);
static_assert(unit_vec<double, 3>(0) * 2.0 + unit_vec<double, 3>(1) * -3.0 == vec3d{2.0, -3.0, 0.0});
}  // namespace
