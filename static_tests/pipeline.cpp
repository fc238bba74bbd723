// static_assert suite for <cxform/pipeline.hpp>: heterogeneous pipelines applied, folded into
// one matrix keeping the structure, and inspected (length, kinds, handedness, determinant), all
// in constant expressions. static_assert rather than BOOST_HANA_CONSTANT_CHECK, which at
// namespace scope defines a global.
#include <cxform/affine.hpp>
#include <cxform/approx.hpp>
#include <cxform/geometry.hpp>
#include <cxform/pipeline.hpp>
#include <cxform/projection.hpp>
#include <cxform/reflection.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>
#include <cxform/shear.hpp>

#include <boost/hana/integral_constant.hpp>

#include <array>
#include <type_traits>

#include "support/counting.hpp"

namespace {
using namespace cxform;
using namespace cxform::literals;
namespace hana = boost::hana;

constexpr auto rz = rotation_z(30.0_deg);
constexpr auto sc = scale(2.0, 3.0, 1.0);
constexpr auto sh = shear_xz(0.5, 0.25);
constexpr auto p = pipeline(rz, sc, sh);
constexpr vec3d v{1.5, -2.0, 3.25};

// Applied in order, each step's own product: p(v) == v R S H, bit for bit.
static_assert(p(v) == v * rz * sc * sh);
static_assert(pipeline(sc)(v) == v * sc);

// Step count, steps and their compile-time structures.
static_assert(p.size == 3 && decltype(step_count(p))::value == 3);
static_assert(step_count(p) == hana::size_c<3>);
// The old spellings, deprecated for one release, still work: apply(p, v) is p(v), length(p) is
// step_count(p).
#if defined(__GNUC__)
#  pragma GCC diagnostic push
#  pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
static_assert(apply(p, v) == p(v) && length(p) == step_count(p));
#if defined(__GNUC__)
#  pragma GCC diagnostic pop
#endif
// A deprecated alias is deprecated: a -Werror build that calls it fails (fail/).
static_assert(step<1>(p) == sc && step(p, hana::size_c<2>) == sh);
static_assert(structures(p) == hana::make_tuple(rotation_z_pattern, scale3_pattern, shear_xz_pattern));

// Folded into one matrix in a constant expression, structure kept: R_z S is gg0/gg0/00g, and the
// shear H_xz (100/g1g/001) fills the last column of the middle row only.
constexpr auto rs = compose(pipeline(rz, sc));
static_assert(decltype(rs)::structure == pattern_from<3, 3>("gg0 gg0 00g"));
static_assert(rs == rz * sc && rs.dense() == rz.dense() * sc.dense());
constexpr auto m = compose(p);
static_assert(decltype(m)::structure == pattern_from<3, 3>("ggg ggg 00g"));
static_assert(within_abs(v * m, p(v), 1e-15));
// R_x R_z keeps its one zero.
static_assert(decltype(compose(pipeline(rotation_x(10.0_deg), rotation_z(20.0_deg))))::structure ==
              pattern_from<3, 3>("gg0 ggg ggg"));
// A dense step makes the fold dense from there on.
constexpr mat3d dense_step{{{1, 2, 0}, {0, 1, 0}, {0, 0, 2}}};
static_assert(std::is_same_v<decltype(compose(pipeline(rz, dense_step, sc))), mat3d>);

// Kinds of the steps, judged from their values.
static_assert(kinds(p) == std::array{transform_kind::rotation, transform_kind::scale, transform_kind::shear});
static_assert(kinds(pipeline(reflection_xy<double>(), projection_xz<double>(), identity<double, 3>())) ==
              std::array{transform_kind::reflection, transform_kind::projection, transform_kind::identity});
static_assert(kind_of(projection(vec3d{0.6, 0.8, 0.0})) == transform_kind::projection);
static_assert(kind_of(compose(p)) == transform_kind::general);

// Handedness and determinant: det(R S H) = 1 · 6 · 1.
static_assert(preserves_handedness(p));
static_assert(within_abs(determinant(p), 6.0, 1e-14));
static_assert(!preserves_handedness(pipeline(rz, reflection_xz<double>())));
static_assert(preserves_handedness(pipeline(reflection_xy<double>(), rz, reflection_yz<double>())));
static_assert(!preserves_handedness(pipeline(rz, projection_xy<double>())));
static_assert(determinant(pipeline(reflection_xy<double>(), scale(2.0, 2.0, 2.0))) == -8.0);

// Extending a pipeline.
constexpr auto p4 = then(p, reflection_yz<double>());
static_assert(p4.size == 4 && p4(v) == p(v) * reflection_yz<double>());
static_assert(then(pipeline(rz), pipeline(sc, sh)).size == 3 && then(pipeline(rz), pipeline(sc, sh))(v) == p(v));

// 2D pipelines too.
constexpr auto p2 = pipeline(rotation(90.0_deg), shear_x(0.5), scale(2.0, 4.0));
static_assert(p2(vec2d{1.0, 0.0}) == vec2d{1.0, 4.0});
static_assert(kinds(p2) == std::array{transform_kind::rotation, transform_kind::shear, transform_kind::scale});
static_assert(determinant(p2) == 8.0 && preserves_handedness(p2));

// Affine steps (affine.hpp) and typed points (geometry.hpp): a point is translated, a direction
// is not, and compose() gives the affine transform of the whole.
constexpr auto pa = pipeline(rotation_z(90.0_deg), translation(1.0, 2.0, 3.0), scale(2.0, 2.0, 2.0));
static_assert(pa(point3d{1.0, 0.0, 0.0}) == point3d{2.0, 6.0, 6.0});      // (0,1,0) + t, then × 2
static_assert(pa(direction3d{1.0, 0.0, 0.0}) == direction3d{0.0, 2.0, 0.0});
static_assert(std::is_same_v<decltype(compose(pa)), affine3d>);
static_assert(point3d{1.0, 0.0, 0.0} * compose(pa) == point3d{2.0, 6.0, 6.0});
static_assert(kinds(pa) == std::array{transform_kind::rotation, transform_kind::translation, transform_kind::scale});
static_assert(kind_of(to_affine(rotation_z(30.0_deg))) == transform_kind::rotation);
static_assert(preserves_handedness(pa) && determinant(pa) == 8.0);

// Steps that do not chain do not apply.
template <class P, class V>
concept applies = requires(const P& q, const V& x) { q(x); };
static_assert(applies<decltype(p), vec3d> && !applies<decltype(p), vec2d> && !applies<decltype(p2), vec3d>);
}  // namespace

// docs/structure.md's example: the folded R_z · S · H_xy is gg0/gg0/ggg and costs 7 multiplies and
// 4 adds per vector (applying the three steps in turn: 4 + 3 + 2 multiplies, 2 + 0 + 2 adds).
namespace {
constexpr auto doc_p = cxform::pipeline(cxform::rotation_z(30.0_deg), cxform::scale(2.0, 3.0, 1.0),
                                        cxform::shear_xy(0.5, 0.25));
constexpr auto doc_m = cxform::compose(doc_p);
static_assert(decltype(doc_m)::structure == cxform::pattern_from<3, 3>("gg0 gg0 ggg"));
static_assert(cxform_test::counts_are(cxform_test::count_ops([](cxform_test::op_counts& c) {
                  (void)(cxform_test::counted(v, c) * cxform_test::counted(doc_m, c));
              }), 7, 4));
static_assert(cxform_test::counts_are(cxform_test::count_ops([](cxform_test::op_counts& c) {
                  (void)(cxform_test::counted(v, c) * cxform_test::counted(cxform::step<0>(doc_p), c) *
                         cxform_test::counted(cxform::step<1>(doc_p), c) *
                         cxform_test::counted(cxform::step<2>(doc_p), c));
              }), 9, 4));
}  // namespace
