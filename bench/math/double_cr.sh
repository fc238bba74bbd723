#!/usr/bin/env bash
# Double correct rounding, measured: for each function, every input of CORE-MATH's public
# hard-to-round list (with -x; atan2 with its sign and swap variants) and N random inputs (half
# uniform over the encodings of the whole range, half uniform in value on [-8, 8], asin and acos
# [-1, 1]) against MPFR (math_accuracy --double-cr), the functions spread over the cores.
#   bench/math/double_cr.sh BUILD_DIR [WC_DIR] [N] [FN...]
# BUILD_DIR: a build with the benchmarks (cmake --workflow --preset bench); WC_DIR: the lists
# (default ../shared/data/worst-cases beside the repository); N: random inputs per function
# (default 10000000). Exit 0 only if every result is correctly rounded.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
exe="${1:?usage: bench/math/double_cr.sh BUILD_DIR [WC_DIR] [N] [FN...]}/bench/math/math_accuracy"
wc="${2:-$here/../../../shared/data/worst-cases}"
n="${3:-10000000}"
shift $(($# < 3 ? $# : 3))
fns=("$@")
((${#fns[@]})) || fns=(sin cos tan asin acos atan atan2)
start=$(date +%s)
printf '%s\n' "${fns[@]}" | xargs -P "$(nproc)" -I{} "$exe" --double-cr {} "$wc" "$n" | sort && status=0 || status=1
echo "($(($(date +%s) - start)) s on $(nproc) cores)"
exit "$status"
