# Compiles DIR/c_vs_cpp.cpp (with the generated headers in DIR) and runs it (through EMULATOR, a
# ;-list, when cross-compiling): exit 0 = same bits. CXX_FLAGS: the project's CMAKE_CXX_FLAGS
# (e.g. -stdlib=libc++), a ;-list.
execute_process(COMMAND "${CXX}" ${CXX_FLAGS} -std=c++20 -O1 "-I${DIR}" "-I${INCLUDE}" "${DIR}/c_vs_cpp.cpp"
                        -o "${DIR}/c_vs_cpp"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "compilation failed:\n${out}${err}")
endif()
execute_process(COMMAND ${EMULATOR} "${DIR}/c_vs_cpp" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the C header's values differ from the C++ header's")
endif()
