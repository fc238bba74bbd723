// EXPECT: angle_must_be_an_angle_write_degrees_x_or_radians_x<double>
// A bare number where an angle is wanted: degrees or radians? The error says to write degrees(x)
// or radians(x).
#include <cxform/cxform.hpp>

int main() {
    const auto m = cxform::rotation_z(30.0);
    (void)m;
}
