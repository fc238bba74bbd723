# Determinism: the same math gives the same bits at compile time and at run time under every flag
# set of variants.cmake. One executable per flag set compares its constant-evaluated tables with
# run-time recomputation (exit 0 = all bits equal).
include(variants.cmake)
cxform_add_determinism_variants("" determinism.cpp CXFORM_DETERMINISM_FLAGS)
