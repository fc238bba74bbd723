#!/usr/bin/env bash
# The determinism flag matrix of docs/determinism.md, every cell: tests/determinism (math,
# 18,432 values) and tests/determinism_core (products, 8,448 values) built by each compiler for
# each target with each flag set, run (AArch64 under qemu-aarch64), and reported as a Markdown
# table whose cells read "same bits", "N differ" (math + core values) or "named error" (the
# build stopped with cxform's #error, as it must for the flag sets it refuses).
# CI runs a subset of these cells as CTest tests (docs/determinism.md, "How it is tested");
# this script is the whole matrix, for the record.
#   tools/flag-matrix.sh [COMPILER...]    default: g++ clang++-14 clang++-19
# Needs the packages of `sudo tools/deps.sh all`. About 4 minutes on 2 cores.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
compilers=("$@")
((${#compilers[@]})) || compilers=(g++ clang++-14 clang++-19)
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

flag_sets=("-O0" "-O2" "-O3 -march=native" "-O2 -march=haswell -ffp-contract=fast" "-O2 -ffast-math"
           "-Ofast" "-O2 -funsafe-math-optimizations" "-O2 -ffinite-math-only" "-O2 -frounding-math"
           "-O2 -m32 -mfpmath=387")

# One cell: compiler, target (x86-64 | aarch64), flags -> its result line in ${work}.
cell() {
    local cxx="$1" target="$2" flags="$3" set="$3"
    local cmd=("${cxx}") run=()
    if [[ "${target}" == aarch64 ]]; then
        # Native-CPU and x86-only flags have AArch64 counterparts (FMA is in the base ISA).
        flags="${flags/-march=native/}"
        flags="${flags/-march=haswell/}"
        [[ "${flags}" == *-m32* ]] && return 0
        if [[ "${cxx}" == g++* ]]; then cmd=(aarch64-linux-gnu-g++); else cmd+=(--target=aarch64-linux-gnu); fi
        run=(qemu-aarch64 -L /usr/aarch64-linux-gnu)
    fi
    [[ "${cxx}" == clang* ]] && cmd+=(-fconstexpr-steps=16777216 -Wno-deprecated-ofast -Wno-unknown-warning-option)
    local key total=0 out
    key="$(echo "${cxx} ${target} ${flags}" | tr -c 'a-zA-Z0-9\n' _)"
    for program in determinism/determinism.cpp determinism_core/determinism_core.cpp; do
        local exe="${work}/${key}_$(basename "${program}" .cpp)"
        # shellcheck disable=SC2086  # the flag set is a list of words
        if ! out=$("${cmd[@]}" -std=c++20 -I"${root}/include" ${flags} -DCXFORM_DETERMINISM_FLAGS="\"${flags}\"" \
                   "${root}/tests/${program}" -o "${exe}" 2>&1); then
            if grep -q "error: .*cxform: " <<<"${out}"; then
                printf '%s|%s|%s|named error\n' "${cxx}" "${target}" "${set}" > "${work}/${key}.result"
            else
                printf '%s|%s|%s|BUILD FAILED: %s\n' "${cxx}" "${target}" "${set}" \
                    "$(grep -m1 error <<<"${out}")" > "${work}/${key}.result"
            fi
            return 0
        fi
        out=$("${run[@]}" "${exe}" 2>&1 | tail -1) || true
        # "N mismatches in ..." (math) / "core determinism (...): N of M values differ" (core)
        local n
        n=$(sed -nE 's/^([0-9]+) mismatches.*/\1/p; s/.*: ([0-9]+) of [0-9]+ values differ.*/\1/p' <<<"${out}")
        [[ -n "${n}" ]] || n="crashed or printed nothing"
        total=$((total + n))
    done
    local result="same bits"
    ((total == 0)) || result="**${total} differ**"
    printf '%s|%s|%s|%s\n' "${cxx}" "${target}" "${set}" "${result}" > "${work}/${key}.result"
}
export -f cell
export root work

for cxx in "${compilers[@]}"; do
    for target in x86-64 aarch64; do
        for flags in "${flag_sets[@]}"; do printf '%s\0%s\0%s\0' "${cxx}" "${target}" "${flags}"; done
    done
done | xargs -0 -n3 -P2 bash -c 'cell "$@"' _

# The table: one row per flag set, one column per compiler and target.
header="| flag set |"
rule="|---|"
for cxx in "${compilers[@]}"; do
    for target in x86-64 aarch64; do header+=" ${cxx%%-[0-9]*} $("${cxx}" -dumpversion) ${target} |"; rule+="---|"; done
done
echo "${header}"
echo "${rule}"
for flags in "${flag_sets[@]}"; do
    row="| \`${flags}\` |"
    for cxx in "${compilers[@]}"; do
        for target in x86-64 aarch64; do
            r=$(cat "${work}"/*.result | awk -F'|' -v c="${cxx}" -v t="${target}" -v f="${flags}" '$1 == c && $2 == t && $3 == f { print $4 }')
            [[ -n "${r}" ]] || r="n/a"
            row+=" ${r} |"
        done
    done
    echo "${row}"
done
