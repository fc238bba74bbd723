#!/usr/bin/env bash
# Compile-time cost of cxform's orientation and homogeneous transforms: Clang constexpr steps
# per call, by bisecting -fconstexpr-steps on one constant expression that evaluates N calls in a
# loop (inputs generated in the loop without square roots; the "inputs only" row is that
# overhead, so a call's own cost is its row minus that one). Same method as bench/math/compile_cost.sh.
# usage: bench/orientation/compile_cost.sh [include-dir]   (default: the repository's include/)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
inc="${1:-$here/../../include}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
CLANG="${CLANG:-clang++}"
N=256

steps_for() {  # $1 = expression of q (quatd), p (quatd), t (double), m (mat3d), i (int); $2 = result type
    cat > "$tmp/s.cpp" <<EOT
#include <array>
#include <cxform/cxform.hpp>
#include <cxform/quat.hpp>
using namespace cxform;
using namespace cxform::literals;
constexpr int n = $N;
constexpr quatd make(int i) {
    const double a = (i % 16 - 8) / 8.0, b = (i / 16 % 16 - 8) / 8.0, c = (i / 256 - 8) / 8.0;
    const double s = a * a + b * b + c * c, d = 1.0 + s;
    return {(1.0 - s) / d, (2.0 * a) / d, (2.0 * b) / d, (2.0 * c) / d};
}
constexpr auto tab = [] {
    std::array<$2, n> r{};
    for (int i = 0; i < n; ++i) {
        const quatd q = make(i), p = make(4095 - i);
        const double t = i / 4096.0;
        [[maybe_unused]] const mat3d m = mat3d{{{0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}};
        (void)q; (void)p; (void)t;
        r[static_cast<std::size_t>(i)] = $1;
    }
    return r;
}();
int main() { return sizeof(tab) > 0 ? 0 : 1; }
EOT
    local lo=0 hi=$((4000 * N))
    if ! "$CLANG" -std=c++20 -fsyntax-only -fconstexpr-steps=$hi -I"$inc" "$tmp/s.cpp" >"$tmp/err" 2>&1; then
        echo "does not compile: $(head -c 300 "$tmp/err")" >&2; echo "fails"; return
    fi
    while ((hi - lo > 1)); do
        local mid=$(((lo + hi) / 2))
        if "$CLANG" -std=c++20 -fsyntax-only -fconstexpr-steps=$mid -I"$inc" "$tmp/s.cpp" >/dev/null 2>&1; then hi=$mid; else lo=$mid; fi
    done
    echo "$hi"
}

echo "## Clang $("$CLANG" -dumpversion) constexpr steps per call (N = $N calls in one loop)"
echo "| call | steps/call (loop and inputs included) |"
echo "|---|---|"
while IFS='|' read -r label expr type; do
    [[ -z "$label" ]] && continue
    s=$(steps_for "$expr" "$type")
    printf '| %s | %s |\n' "$label" "$(awk -v s="$s" -v n=$N 'BEGIN { printf "%.1f", s / n }')"
done < "${COST_TABLE:-/dev/stdin}" <<'EOT'
inputs only (two quaternions)|q.w + p.w|double
q * p|q * p|quatd
to_matrix(q)|to_matrix(q)|mat3d
to_quat(m), m a quarter turn|to_quat(m)|quatd
to_quat(to_matrix(q))|to_quat(to_matrix(q))|quatd
slerp(q, p, t)|slerp(q, p, t)|quatd
nlerp(q, p, t)|nlerp(q, p, t)|quatd
pow(q, t)|pow(q, t)|quatd
rotate(v, q)|rotate(vec3d{1.0, 2.0, 3.0}, q)|vec3d
to_quat(axis, degrees)|to_quat(vec3d{0.0, 0.0, 1.0}, degrees(i * 1.40625))|quatd
EOT
