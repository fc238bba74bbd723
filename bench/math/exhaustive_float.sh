#!/usr/bin/env bash
# Every float input (all 2^32 encodings but NaN and infinity) of each unary function against the
# correctly rounded value (math_accuracy --exhaustive-float: glibc's double as a filter, MPFR
# where that is within 8 double ulps of a float rounding boundary), split over the cores.
# Prints each function's count of results not correctly rounded, each such input, and the time.
#   bench/math/exhaustive_float.sh BUILD_DIR [FN...]   default FN: sin cos tan asin acos atan sqrt
# BUILD_DIR: a build with the benchmarks (cmake --workflow --preset bench). Exit 0 only if every
# result is correctly rounded.
set -euo pipefail
exe="${1:?usage: bench/math/exhaustive_float.sh BUILD_DIR [FN...]}/bench/math/math_accuracy"
shift
fns=("$@")
((${#fns[@]})) || fns=(sin cos tan asin acos atan sqrt)
parts=$(nproc)
status=0
for f in "${fns[@]}"; do
    start=$(date +%s)
    out=$(for ((p = 0; p < parts; ++p)); do "${exe}" --exhaustive-float "${f}" "${p}" "${parts}" & done; wait) || status=1
    grep "^not correctly rounded" <<<"${out}" || true
    total=$(awk '/^float /{ for (i = 1; i <= NF; ++i) if ($i == "inputs,") { n += $(i - 1); bad += $(i + 1) } }
                 END { printf "%.0f inputs, %.0f not correctly rounded", n, bad }' <<<"${out}")
    echo "float ${f}: ${total} ($(($(date +%s) - start)) s on ${parts} cores)"
    grep -q ", 0 not correctly rounded" <<<"${total}" || status=1
done
exit "${status}"
