// Header hygiene: function-like min/max macros (the windows.h habit, without NOMINMAX) defined
// before any standard header. libstdc++ #undefs them in <bits/c++config.h>, but libc++ keeps them
// (it pushes, undefines and restores them around its own code), so with libc++ cxform's own
// spelling must survive them: `(std::numeric_limits<T>::max)()`, `(std::min)(a, b)`.
#define min(a, b) ((a) < (b) ? (a) : (b))
#define max(a, b) ((a) > (b) ? (a) : (b))

#include <cxform/cxform.hpp>
#include <cxform/io.hpp>

#include "hygiene/use_everything.hpp"

int main() {}
