// EXPECT: vector_size_must_equal_matrix_rows<2, 3>
// A 2D row vector times a 3x3 rotation: the one error names both sizes (it was 247 lines listing
// every operator*). static_tests/hygiene checks that the diagnostic stays short.
#include <cxform/cxform.hpp>

using namespace cxform::literals;

int main() {
    const cxform::vec2d v{1.0, 2.0};
    const auto r = v * cxform::rotation_z(30_deg);
    (void)r;
}
