// static_assert suite for <cxform/bake.hpp>: baking arrays of Hana-adapted vertex structs in
// constant expressions. References: hand-computed images under exact transforms, and the typed
// geometry operations of geometry.hpp applied one vertex at a time.
#include <boost/hana/adapt_struct.hpp>
#include <boost/hana/define_struct.hpp>

#include <array>
#include <cstdint>

#include <cxform/approx.hpp>
#include <cxform/bake.hpp>
#include <cxform/euler.hpp>
#include <cxform/quat.hpp>
#include <cxform/structure.hpp>

namespace demo {
using namespace cxform;

// A vertex declared with BOOST_HANA_DEFINE_STRUCT.
struct vertex {
    BOOST_HANA_DEFINE_STRUCT(vertex,
        (point3f, position),
        (normal3f, normal),
        (vec2f, uv),
        (std::uint32_t, colour));
};

// A vertex adapted after the fact with BOOST_HANA_ADAPT_STRUCT; with a direction (tangent) and
// no normal.
struct line_vertex {
    point3d position;
    direction3d tangent;
    int id;
};
}  // namespace demo
BOOST_HANA_ADAPT_STRUCT(demo::line_vertex, position, tangent, id);

namespace {
using namespace cxform;
using demo::line_vertex;
using demo::vertex;

constexpr std::array<vertex, 2> quad{{
    {point3f{1.0f, 0.0f, 0.0f}, normal3f{0.0f, 0.0f, 1.0f}, vec2f{0.0f, 0.0f}, 0xff0000ffu},
    {point3f{0.0f, 1.0f, 0.0f}, normal3f{1.0f, 0.0f, 0.0f}, vec2f{1.0f, 0.5f}, 0x00ff00ffu},
}};

static_assert(is_bakeable_vertex_v<vertex> && is_bakeable_vertex_v<line_vertex>);
static_assert(!is_bakeable_vertex_v<vec3f>);

// Rotate a quarter turn about z (x -> y), then scale x by 2, then translate by (1, 2, 3).
constexpr mat3f rz90{{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}};
constexpr mat3f sx2{{{2, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
constexpr affine3f xf = rz90 * sx2 * translation(1.0f, 2.0f, 3.0f);
constexpr auto baked = bake(quad, xf);

// (1,0,0) -> (0,1,0) -> (0,1,0) -> (1,3,3);  (0,1,0) -> (-1,0,0) -> (-2,0,0) -> (-1,2,3).
static_assert(baked[0].position == point3f{1.0f, 3.0f, 3.0f});
static_assert(baked[1].position == point3f{-1.0f, 2.0f, 3.0f});
// Normals: (0,0,1) stays; (1,0,0) -> rotated (0,1,0), the scale is along x: stays (0,1,0).
static_assert(baked[0].normal == normal3f{0.0f, 0.0f, 1.0f});
static_assert(baked[1].normal == normal3f{0.0f, 1.0f, 0.0f});
// Everything else untouched.
static_assert(baked[1].uv == vec2f{1.0f, 0.5f} && baked[0].colour == 0xff0000ffu);
// Element by element, bake equals the typed geometry operations.
static_assert(baked[1].position == quad[1].position * xf && baked[1].normal == quad[1].normal * xf);

// A non-uniform scale keeps baked normals perpendicular: face x + y = 1 with normal (1,1,0)/√2.
constexpr std::array<vertex, 1> slanted{{
    {point3f{1.0f, 0.0f, 0.0f}, normal3f(normalize(vec3f{1.0f, 1.0f, 0.0f})), vec2f{}, 0u}}};
constexpr auto slanted_scaled = bake(slanted, sx2);  // a bare matrix: no translation
static_assert(dot(slanted_scaled[0].normal.coords, vec3f{2.0f, -1.0f, 0.0f}) == 0.0f);
static_assert(within_ulps(slanted_scaled[0].normal.coords, normalize(vec3f{1.0f, 2.0f, 0.0f}), 2));

// ADAPT_STRUCT vertex, double, a structured matrix; the id is copied, the tangent ignores the
// translation.
constexpr std::array<line_vertex, 2> line{{{point3d{0.0, 0.0, 0.0}, direction3d{1.0, 0.0, 0.0}, 7},
                                           {point3d{2.0, 0.0, 0.0}, direction3d{1.0, 0.0, 0.0}, 8}}};
constexpr auto rz_struct = make_structured<pattern_from<3, 3>("gg0 gg0 001")>(
    mat3d{{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}});
constexpr auto line_baked = bake(line, rz_struct * translation(0.0, 0.0, 5.0));
static_assert(line_baked[1].position == point3d{0.0, 2.0, 5.0});
static_assert(line_baked[0].tangent == direction3d{0.0, 1.0, 0.0} && line_baked[1].id == 8);
// A projection is fine when there are no normals (points and directions only).
constexpr auto flat = bake(line, mat3d{{{1, 0, 0}, {0, 0, 0}, {0, 0, 1}}});
static_assert(flat[1].position == point3d{2.0, 0.0, 0.0});

// Orientation kinds (issue 12): a quaternion and Euler angles are 3x3 matrix_like, so bake takes
// them directly and through the affine transforms built from them.
// Half a turn about z, [0, (0, 0, 1)]: x -> -x, y -> -y, exactly.
constexpr quat<float> qz180{0.0f, 0.0f, 0.0f, 1.0f};
constexpr auto q_baked = bake(quad, qz180);
static_assert(q_baked[0].position == point3f{-1.0f, 0.0f, 0.0f} && q_baked[1].position == point3f{0.0f, -1.0f, 0.0f});
static_assert(q_baked[1].normal == normal3f{-1.0f, 0.0f, 0.0f} && q_baked[1].uv == vec2f{1.0f, 0.5f});
// A quaternion composed with a translation (quat * affine: an affine), and a general one: each
// vertex as the typed geometry operations give it under to_affine(q) * t.
constexpr auto q30 = normalize(quat<float>{0.9f, 0.1f, -0.3f, 0.2f});
constexpr affine3f q_then_t = q30 * translation(1.0f, 2.0f, 3.0f);
constexpr auto qt_baked = bake(quad, q_then_t);
static_assert(qt_baked[0].position == quad[0].position * q_then_t && qt_baked[1].normal == quad[1].normal * q_then_t);
static_assert(within_ulps(qt_baked[0].position.coords, quad[0].position.coords * to_matrix(q30) + vec3f{1.0f, 2.0f, 3.0f}, 2));
// Euler angles: a quarter turn about z (intrinsic z-y-x, multiples of 90 degrees: exact) is rz90.
constexpr euler_angles<float, intrinsic_zyx> ez90{degrees(90.0f), degrees(0.0f), degrees(0.0f)};
static_assert(bake(quad, ez90)[0].position == point3f{0.0f, 1.0f, 0.0f});
static_assert(bake(quad, ez90 * sx2 * translation(1.0f, 2.0f, 3.0f))[1].position == baked[1].position);
// A general Euler rotation and heading-pitch-bank, composed: bake equals the per-vertex operations.
constexpr euler_angles<double, extrinsic_xyz> exyz{radians(0.1), radians(-0.2), radians(0.3)};
constexpr affine3d e_then_t = exyz * translation(0.0, 0.0, 5.0);
constexpr auto e_baked = bake(line, e_then_t);
static_assert(e_baked[1].position == line[1].position * e_then_t && e_baked[1].tangent == line[1].tangent * e_then_t);
constexpr auto hpb = object_to_upright(heading_pitch_bank<double>{degrees(30.0), degrees(-20.0), degrees(10.0)});
static_assert(bake(line, hpb * e_then_t)[1].position == line[1].position * (hpb * e_then_t));

// An empty array bakes to an empty array.
static_assert(bake(std::array<vertex, 0>{}, xf).empty());
}  // namespace
