// EXPECT: vector_and_matrix_must_have_the_same_scalar_type<float, double>
// A float vector times a double matrix: no silent conversion; the error names both scalar types.
#include <cxform/cxform.hpp>

int main() {
    const cxform::vec3f v{1.0f, 2.0f, 3.0f};
    const auto r = v * cxform::identity<double, 3>();
    (void)r;
}
