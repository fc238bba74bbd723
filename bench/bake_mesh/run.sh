#!/bin/sh
# cxform-bake on a big mesh, against tinyobjloader loading the same file.
#   bench/bake_mesh/run.sh BUILD_DIR [N]     (BUILD_DIR: a Release build with cxform-bake built)
# Generates an N x N grid OBJ (default 1000: 1,000,000 vertices with uvs and normals, 1,996,002
# triangles, 210 MB), then measures with /usr/bin/time (wall, user+sys CPU, peak RSS):
#   1. tinyobjloader (Debian libtinyobjloader-dev) loading it, triangulated;
#   2. cxform-bake -f bin baking it (positions, normals, uvs, indices);
#   3. compiling a C program that uses the baked header, assembling the .S, linking.
set -eu
build=$1
n=${2:-1000}
here=$(cd "$(dirname "$0")" && pwd)
tool="$build/tools/cxform-bake/cxform-bake"
work="$build/bench_bake_mesh"
mkdir -p "$work"
cd "$work"
[ -f "grid$n.obj" ] || python3 "$here/generate_mesh.py" "grid$n.obj" "$n"
c++ -O2 -DNDEBUG "$here/tinyobj_load.cpp" -o tinyobj_load
cat > main.c <<'EOC'
#include <stdio.h>
#include "grid.h"
int main(void) {
    double s = 0;
    for (unsigned i = 0; i < GRID_INDEX_COUNT; ++i) s += grid_positions[grid_indices[i]][1];
    printf("%u vertices, %u indices, checksum %.9g\n", (unsigned)GRID_VERTEX_COUNT, (unsigned)GRID_INDEX_COUNT, s);
    return 0;
}
EOC
t() { label=$1; shift; /usr/bin/time -f "$label: %e s wall, %U + %S s CPU, %M KB peak" "$@"; }
ls -l "grid$n.obj"
t "tinyobjloader load" ./tinyobj_load "grid$n.obj"
t "cxform-bake -f bin" "$tool" -f bin -n grid -o grid.h --mesh "grid$n.obj" "rotation_y(30deg) * scale(2, 1, 1)"
ls -l grid.bin
t "cc -O2 -c main.c" cc -O2 -c main.c -o main.o
t "cc -c grid.S" cc -c grid.S -o grid.o
t "cc (link)" cc main.o grid.o -o app
./app
