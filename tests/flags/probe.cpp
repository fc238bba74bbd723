// A translation unit using cxform's math, products and transforms: compiled with a flag set that
// cannot keep run-time bits equal to compile-time bits, it must stop with cxform's named error.
#include <cxform/config.hpp>  // first: its checks stop the build before anything else
#include <cxform/cxform.hpp>

int main() {
    volatile double x = 0.3;
    return cxform::sin(x) > 1.0 ? 1 : 0;
}
