# Determinism of the core products (vec.hpp, mat.hpp): dense v * M, M * v, M * M, cross,
# determinant and inverse give the constant evaluator's bits at run time, under every flag set of
# tests/determinism/variants.cmake (FMA, SLP vectorization at -O3 included).
include(../determinism/variants.cmake)
cxform_add_determinism_variants(core_ determinism_core.cpp CXFORM_DETERMINISM_FLAGS)
