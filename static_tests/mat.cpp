// static_assert suite for <cxform/mat.hpp>.
#include <cxform/approx.hpp>
#include <cxform/mat.hpp>

namespace {
using namespace cxform;

static_assert(std::is_aggregate_v<mat3d>);
static_assert(mat2d{{{1.0, 2.0}, {3.0, 4.0}}}[1][0] == 3.0);  // row-major

constexpr mat3d m{{{1, 2, 3}, {4, 5, 6}, {7, 8, 10}}};
constexpr mat<double, 2, 3> m23{{{1, 2, 3}, {4, 5, 6}}};
constexpr vec3d v{1.0, -1.0, 2.0};

// Row-vector convention: v * M uses M's columns; M * v its rows; v * M == Mᵀ * v.
static_assert(v * m == vec3d{1 - 4 + 14, 2 - 5 + 16, 3 - 6 + 20});
static_assert(m * v == vec3d{1 - 2 + 6, 4 - 5 + 12, 7 - 8 + 20});
static_assert(v * m == transpose(m) * v);
static_assert(vec2d{1.0, 2.0} * m23 == vec3d{9.0, 12.0, 15.0});
static_assert(transpose(transpose(m23)) == m23);

// Composition: v * (A * B) == (v * A) * B, so A applies first.
constexpr mat3d a{{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}};
constexpr mat3d b{{{2, 0, 0}, {0, 3, 0}, {0, 0, 4}}};
static_assert(v * (a * b) == (v * a) * b);
static_assert(a * b != b * a);
static_assert(identity<double, 3>() * m == m && m * identity<double, 3>() == m);

// Determinants: hand-expanded values; multiplicative; transpose-invariant.
static_assert(determinant(mat2d{{{3, 8}, {4, 6}}}) == -14.0);
static_assert(determinant(m) == -3.0);
static_assert(determinant(a * b) == determinant(a) * determinant(b));
static_assert(determinant(transpose(m)) == determinant(m));
constexpr mat4d m4{{{2, 0, 0, 1}, {0, 3, 0, 0}, {0, 0, 4, 0}, {1, 0, 0, 1}}};
static_assert(determinant(m4) == 12.0);  // 2·3·4·1 − 1·3·4·1

// Inverse by the classical adjoint: exact on these integer matrices.
static_assert(inverse(b) == mat3d{{{0.5, 0, 0}, {0, 1.0 / 3.0, 0}, {0, 0, 0.25}}});
static_assert(inverse(a) == transpose(a));
static_assert(within_abs(inverse(m) * m, identity<double, 3>(), 1e-15));
static_assert(within_abs(m4 * inverse(m4), identity<double, 4>(), 1e-15));
static_assert(!try_inverse(mat3d{{{1, 2, 3}, {2, 4, 6}, {0, 0, 1}}}).has_value());
static_assert(try_inverse(mat2d{{{2, 0}, {0, 2}}}).value() == mat2d{{{0.5, 0}, {0, 0.5}}});

// Mismatched sizes do not compile.
template <class A, class B>
concept multipliable = requires(A x, B y) { x * y; };
static_assert(multipliable<vec3d, mat3d> && multipliable<vec2d, mat<double, 2, 3>>);
static_assert(!multipliable<vec3d, mat<double, 2, 3>>);
static_assert(!multipliable<mat<double, 2, 3>, mat<double, 2, 3>>);
static_assert(!multipliable<vec3d, mat3f>);

// Approximate comparison.
static_assert(ulp_distance(1.0, 1.0 + 2.220446049250313e-16) == 1);
static_assert(ulp_distance(-0.0, 0.0) == 0);
static_assert(ulp_distance(-std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::denorm_min()) == 2);
static_assert(ulp_distance(1.0f, 1.0f + 1.1920929e-7f) == 1);
static_assert(within_ulps(1.0L, 1.0L + std::numeric_limits<long double>::epsilon(), 1));
static_assert(!within_ulps(1.0L, 1.0L + 4 * std::numeric_limits<long double>::epsilon(), 3));
static_assert(!within_ulps(std::numeric_limits<double>::quiet_NaN(), 1.0, 1000));
}  // namespace

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
static_assert(!cxform::try_inverse(cxform::mat2d{{{nan, 0.0}, {0.0, 1.0}}}).has_value());
static_assert(!cxform::try_inverse(cxform::mat2d{{{inf, 0.0}, {0.0, 1.0}}}).has_value());
}  // namespace

// Robustness of the approximate comparisons and of try_inverse on extreme input.
namespace {
using namespace cxform;
constexpr double dmax = std::numeric_limits<double>::max();
static_assert(ulp_distance(2.0, -2.0) == 2 * ulp_distance(0.0, 2.0));  // no signed overflow
static_assert(ulp_distance(inf, -inf) == 2 * ulp_distance(0.0, inf));
static_assert(ulp_distance(std::numeric_limits<long double>::max(),
                           std::numeric_limits<long double>::max() / 2) > 0);
static_assert(within_abs(inf, inf, 0.0) && !within_abs(inf, -inf, dmax) && !within_abs(inf, 1.0, dmax));
// Huge and tiny matrices invert (scaled by a power of two first, exactly); an inverse beyond the
// finite range is nullopt, not infinity.
static_assert(try_inverse(mat2d{{{0x1p700, 0}, {0, 0x1p700}}}).value() ==
              mat2d{{{0x1p-700, 0}, {0, 0x1p-700}}});
static_assert(try_inverse(mat2d{{{0x1p-1000, 0}, {0, 0x1p-1000}}}).value() ==
              mat2d{{{0x1p1000, 0}, {0, 0x1p1000}}});
static_assert(!try_inverse(mat2d{{{1e-310, 0}, {0, 1e-10}}}).has_value());
static_assert(try_inverse(m).value() == inverse(m));  // ordinary input: the unscaled bits
// Integer matrices have no inverse (division truncates).
template <class T>
concept invertible = requires(mat<T, 2, 2> x) { inverse(x); };
static_assert(invertible<double> && invertible<float> && !invertible<int>);

// zero_mat, column, outer, trace (exact: integers and dyadic rationals).
static_assert(zero_mat<double, 2, 3>() == mat<double, 2, 3>{{{0, 0, 0}, {0, 0, 0}}});
static_assert(zero_mat<int, 3, 3>() + identity<int, 3>() == identity<int, 3>());
static_assert(column(m, 0) == vec3d{1, 4, 7} && column(m, 2) == vec3d{3, 6, 10});
static_assert(column(m23, 1) == vec2d{2, 5});
static_assert(column(m, 1) == transpose(m)[1]);  // column j of M is row j of Mᵀ
static_assert(outer(vec2d{1.0, -2.0}, vec3d{0.5, 3.0, 4.0}) ==
              mat<double, 2, 3>{{{0.5, 3.0, 4.0}, {-1.0, -6.0, -8.0}}});
static_assert(vec2d{2.0, 1.0} * outer(vec2d{1.0, -2.0}, vec3d{0.5, 3.0, 4.0}) ==
              vec3d{0.0, 0.0, 0.0});  // v * (a^T b) = (v . a) b, and (2, 1) . (1, -2) = 0
static_assert(trace(m) == 16.0 && trace(identity<float, 4>()) == 4.0f);
static_assert(trace(outer(v, v)) == dot(v, v));  // tr(a^T a) = |a|^2
}  // namespace
