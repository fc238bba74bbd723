#!/usr/bin/env bash
# Every float input (all 2^32 encodings but NaN and infinity) of each unary function against the
# correctly rounded value (math_accuracy --exhaustive-float: glibc's double as a filter, MPFR
# where that is within 8 double ulps of a float rounding boundary), split over the cores.
# Prints each function's count of results not correctly rounded, each such input, and the time.
#   bench/math/exhaustive_float.sh BUILD_DIR [FN...]
# default FN: sin cos tan asin acos atan sqrt deg turn.
# FN `deg` / `turn`: sin, cos and tan of angles in degrees / turns, against MPFR's sinu, cosu,
# tanu (math_accuracy's reference_unit: an exact reduction and x87 long double as the filter).
# FN `sin_int`, `cos_int`, `tan_int`, `atan_int`, `asin_int`, `acos_int`: the integer float
# functions (targets without a double FPU) against the double path, itself checked against MPFR
# (sin, cos, tan, atan, asin, acos); `deg_int`, `turn_int`:
# those of angles in degrees and turns against the double path (deg, turn).
# BUILD_DIR: a build with the benchmarks (cmake --workflow --preset bench). Exit 0 only if every
# result is correctly rounded.
set -euo pipefail
exe="${1:?usage: bench/math/exhaustive_float.sh BUILD_DIR [FN...]}/bench/math/math_accuracy"
shift
fns=("$@")
((${#fns[@]})) || fns=(sin cos tan asin acos atan sqrt deg turn)
parts=$(nproc)
status=0
for f in "${fns[@]}"; do
    start=$(date +%s)
    out=$(for ((p = 0; p < parts; ++p)); do "${exe}" --exhaustive-float "${f}" "${p}" "${parts}" & done; wait) || status=1
    grep "^not correctly rounded" <<<"${out}" || true
    # One line per function: deg and turn check sin, cos and tan at once.
    totals=$(awk '/^float /{ name = $2; sub(/,$/, "", name)
                     for (i = 1; i <= NF; ++i) if ($i == "inputs,") { n[name] += $(i - 1); bad[name] += $(i + 1) } }
                  END { for (k in n) printf "float %s: %.0f inputs, %.0f not correctly rounded\n", k, n[k], bad[k] }' <<<"${out}" | sort)
    sed "s/\$/ ($(($(date +%s) - start)) s on ${parts} cores)/" <<<"${totals}"
    if grep -qv ", 0 not correctly rounded" <<<"${totals}" || [[ -z "${totals}" ]]; then status=1; fi
done
exit "${status}"
