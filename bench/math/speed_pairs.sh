#!/usr/bin/env bash
# cxform's math against the C library at run time, paired (bench/math/speed_pairs.cpp): every
# function, float and double, throughput and latency, built at -O2 for x86-64 (no -march) with
# each compiler and run in turn; prints one Markdown table per compiler. Ratios > 1: cxform is
# slower. Figures and reading: docs/math.md, "Run-time speed".
#   bench/math/speed_pairs.sh [rounds]      (default 15; CXX_LIST="g++ clang++" to choose;
#   EXTRA_FLAGS="-march=x86-64-v3" adds flags: with FMA, cxform's exact products use it, as
#   glibc's own functions do on such a CPU, whatever the flags)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for cxx in ${CXX_LIST:-g++ clang++}; do
    # shellcheck disable=SC2086
    "$cxx" -std=c++20 -O2 ${EXTRA_FLAGS:-} -I"$here/../../include" "$here/speed_pairs.cpp" -o "$tmp/pairs"
    echo "## $("$cxx" --version | head -1), -O2${EXTRA_FLAGS:+ $EXTRA_FLAGS}"
    "$tmp/pairs" "${1:-15}"
    echo
done
