#!/usr/bin/env bash
# The determinism flag matrix of docs/determinism.md, every cell: tests/determinism (math,
# 18,432 values) and tests/determinism_core (products, 8,448 values) built by each compiler for
# each target with each flag set, run (AArch64 under qemu-aarch64), and reported as a Markdown
# table whose cells read "same bits", "N differ" (math + core values) or "named error" (the
# build stopped with cxform's #error, as it must for the flag sets it refuses), followed by the
# digests of every cell's compile-time tables, which must agree (identical across compilers and
# targets).
# CI runs a subset of these cells as CTest tests (docs/determinism.md, "How it is tested");
# this script is the whole matrix, for the record.
#   tools/flag-matrix.sh [COMPILER...]    default: g++ clang++-14 clang++-19
#   FLAG_MATRIX_TARGETS="aarch64" tools/flag-matrix.sh clang++-19    one target only
# Exit status 0 only if every cell keeps the bits or stops with the named error (or is the one
# documented gap) and the digests agree. Needs the packages of `sudo tools/deps.sh all`. About 4 minutes on 2 cores.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
compilers=("$@")
((${#compilers[@]})) || compilers=(g++ clang++-14 clang++-19)
read -r -a targets <<<"${FLAG_MATRIX_TARGETS:-x86-64 aarch64}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

flag_sets=("-O0" "-O2" "-O3 -march=native" "-O2 -march=haswell -ffp-contract=fast" "-O2 -ffast-math"
           "-Ofast" "-O2 -funsafe-math-optimizations" "-O2 -ffinite-math-only" "-O2 -frounding-math"
           "-O2 -m32 -mfpmath=387")

# One cell: compiler, target (x86-64 | aarch64), flags -> its result line in ${work}.
cell() {
    local cxx="$1" target="$2" flags="$3" set="$3" name
    name="$(basename "${cxx}")"
    local cmd=("${cxx}") run=()
    if [[ "${target}" == aarch64 ]]; then
        # Native-CPU and x86-only flags have AArch64 counterparts (FMA is in the base ISA).
        flags="${flags/-march=native/}"
        flags="${flags/-march=haswell/}"
        [[ "${flags}" == *-m32* ]] && return 0
        if [[ "${name}" == g++* ]]; then cmd=(aarch64-linux-gnu-g++); else cmd+=(--target=aarch64-linux-gnu); fi
        run=(qemu-aarch64 -L /usr/aarch64-linux-gnu)
    fi
    [[ "${name}" == clang* ]] && cmd+=(-fconstexpr-steps=16777216 -Wno-deprecated-ofast -Wno-unknown-warning-option)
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
        out=$("${run[@]}" "${exe}" 2>&1) || true
        # The digest of the compile-time tables, then "N mismatches in ..." (math) /
        # "core determinism (...): N of M values differ" (core) on the last line.
        sed -nE "s/^digest of the compile-time [^:]*: ([0-9a-f]+)$/$(basename "${program}" .cpp) \1/p" \
            <<<"${out}" >> "${work}/${key}.digests"
        out=$(tail -1 <<<"${out}")
        local n
        n=$(sed -nE 's/^([0-9]+) mismatches.*/\1/p; s/.*: ([0-9]+) of [0-9]+ values differ.*/\1/p' <<<"${out}")
        [[ -n "${n}" ]] || n="crashed or printed nothing"
        total=$((total + n))
    done
    local result="same bits"
    if ((total != 0)); then
        result="**${total} differ**"
        # The documented gap (docs/determinism.md, "Known gaps"): reported, not a failure.
        if [[ "${name}" == clang* && "$("${cxx}" -dumpversion)" == 14.* && "${target}" == aarch64 &&
              "${set}" == *-funsafe-math-optimizations* ]]; then
            result+=" (known gap)"
        fi
    fi
    printf '%s|%s|%s|%s\n' "${cxx}" "${target}" "${set}" "${result}" > "${work}/${key}.result"
}
export -f cell
export root work

for cxx in "${compilers[@]}"; do
    for target in "${targets[@]}"; do
        for flags in "${flag_sets[@]}"; do printf '%s\0%s\0%s\0' "${cxx}" "${target}" "${flags}"; done
    done
done | xargs -0 -n3 -P2 bash -c 'cell "$@"' _

# The table: one row per flag set, one column per compiler and target.
header="| flag set |"
rule="|---|"
for cxx in "${compilers[@]}"; do
    for target in "${targets[@]}"; do name="$(basename "${cxx}")"; header+=" ${name%%-[0-9]*} $("${cxx}" -dumpversion) ${target} |"; rule+="---|"; done
done
echo "${header}"
echo "${rule}"
for flags in "${flag_sets[@]}"; do
    row="| \`${flags}\` |"
    for cxx in "${compilers[@]}"; do
        for target in "${targets[@]}"; do
            r=$(cat "${work}"/*.result | awk -F'|' -v c="${cxx}" -v t="${target}" -v f="${flags}" '$1 == c && $2 == t && $3 == f { print $4 }')
            [[ -n "${r}" ]] || r="n/a"
            row+=" ${r} |"
        done
    done
    echo "${row}"
done

# Identical across compilers and targets: every cell that built printed the same digests of its
# compile-time tables (and its run-time values equal those, cell by cell, in the table above).
digests=$(cat "${work}"/*.digests | sort | uniq -c)
echo
status=0
if [[ $(cut -c9- <<<"${digests}" | awk '{print $1}' | uniq -d) == "" ]]; then
    echo "Compile-time digests: every cell that built agrees (count, program, FNV-1a digest):"
else
    echo "Compile-time digests DIFFER between cells (count, program, digest):"
    status=1
fi
echo "${digests}"
if grep -qvE '\|(same bits|named error|.*\(known gap\))$' "${work}"/*.result; then
    status=1
fi
exit "${status}"
