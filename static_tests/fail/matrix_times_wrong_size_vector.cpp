// EXPECT: matrix_columns_must_equal_vector_size<3, 2>
// Column-vector convention, M * v: a 3x3 matrix times a 2D vector; the error names both sizes.
#include <cxform/cxform.hpp>

int main() {
    const auto r = cxform::identity<double, 3>() * cxform::vec2d{1.0, 2.0};
    (void)r;
}
