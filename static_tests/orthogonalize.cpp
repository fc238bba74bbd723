// static_assert suite for <cxform/orthogonalize.hpp>: Gram–Schmidt (book §6.3.3) and the
// iterative form.
#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/orthogonalize.hpp>
#include <cxform/rotation.hpp>

namespace {
using namespace cxform;
using namespace cxform::literals;

static_assert(gram_schmidt(identity<double, 3>()) == identity<double, 3>());
static_assert(gram_schmidt(mat3d{{{2, 0, 0}, {1, 3, 0}, {1, 1, 4}}}) == identity<double, 3>());
static_assert(gram_schmidt(mat3d{{{0, 3, 0}, {5, 1, 0}, {0, 0, -2}}}) == mat3d{{{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}});
// A rotation drifted by rounding noise becomes orthonormal again, close to where it was.
constexpr mat3d drifted = rotation(vec3d{0.6, 0.0, 0.8}, 50_deg) + mat3d{{{1e-9, -2e-9, 0}, {3e-9, 0, 1e-9}, {0, 2e-9, -1e-9}}};
static_assert(!is_rotation(drifted) && is_rotation(gram_schmidt(drifted)));
static_assert(within_abs(gram_schmidt(drifted), rotation(vec3d{0.6, 0.0, 0.8}, 50_deg), 1e-8));
static_assert(is_rotation(orthogonalize_iterative(drifted)));
static_assert(within_abs(orthogonalize_iterative(drifted), rotation(vec3d{0.6, 0.0, 0.8}, 50_deg), 1e-8));
// The iterative form does not privilege row 0 the way Gram–Schmidt does.
constexpr mat3d skew{{{1, 0.1, 0}, {0.1, 1, 0}, {0, 0, 1}}};
static_assert(within_abs(orthogonalize_iterative(skew, 20)[0][1], -orthogonalize_iterative(skew, 20)[1][0], 1e-12));
static_assert(gram_schmidt(skew)[0][1] > 0.09);  // row 0 kept its direction
// Dependent rows.
static_assert(!try_gram_schmidt(mat3d{{{1, 2, 3}, {2, 4, 6}, {0, 0, 1}}}).has_value());
static_assert(!try_gram_schmidt(mat3d{{{1, 0, 0}, {0, 1, 0}, {1, 1, 1e-12}}}).has_value());
}  // namespace
