// The implementation of Debian's tinygltf (libtinygltf-dev, header-only use: it builds for any
// C++ library and target), without image decoding: cxform-bake reads geometry only.
// TINYGLTF_NO_STB_IMAGE, _NO_STB_IMAGE_WRITE, _NO_EXTERNAL_IMAGE: set for every user of the header
// by CMake (target cxform_bake_tinygltf), so all translation units see one TinyGLTF class.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
