// EXPECT: angle_scalar_type_must_match_axis_use_30_degf_for_float<float, double>
// A float axis with a double angle (30_deg): the error says to write 30_degf (it said "no
// matching function").
#include <cxform/cxform.hpp>

using namespace cxform::literals;

int main() {
    const auto m = cxform::rotation(cxform::vec3f{0.0f, 0.0f, 1.0f}, 30_deg);
    (void)m;
}
