#!/usr/bin/env bash
# What a run-time call of each float function costs on a Cortex-M4F (single-precision FPU only):
# one function per object, `float f(float x) { return cxform::sin(x); }` etc., built with
# arm-none-eabi-g++ -O2 (hard float, fpv4-sp-d16, freestanding); prints the object's code size
# (.text, from arm-none-eabi-size) and the double-precision soft-float helpers it calls
# (__aeabi_d*, undefined symbols: arm-none-eabi-nm -u), which a single-precision FPU cannot run
# in hardware. Linking pulls in libgcc's helpers on top of the sizes shown.
#   bench/math/m4f_size.sh
# Debian: gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
flags=(-std=c++20 -O2 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -ffreestanding
       -fno-exceptions -fno-rtti -I"$here/../../include")
echo "| call (float) | .text bytes | double soft-float helpers called (__aeabi_...) |"
echo "|---|---|---|"
for call in "sin(x)" "cos(x)" "tan(x)" "asin(x)" "acos(x)" "atan(x)" "atan2(x, 0.5f)" "sqrt(x)" \
            "sin(cxform::degrees(x))" "sincos(x).sin"; do
    printf '#include <cxform/angle.hpp>\n#include <cxform/math.hpp>\nfloat f(float x) { return cxform::%s; }\n' \
        "$call" > "$tmp/f.cpp"
    arm-none-eabi-g++ "${flags[@]}" -c "$tmp/f.cpp" -o "$tmp/f.o"
    text=$(arm-none-eabi-size -A "$tmp/f.o" | awk '$1 ~ /^\.text/ { s += $2 } END { print s + 0 }')
    helpers=$(arm-none-eabi-nm -u "$tmp/f.o" | awk '$2 ~ /^__aeabi_d/ { sub(/^__aeabi_/, "", $2); print $2 }' | sort -u | tr '\n' ' ')
    echo "| \`${call}\` | ${text} | ${helpers:-none} |"
done
