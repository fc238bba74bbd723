#!/usr/bin/env bash
# Runs every test leg, each a CMake workflow preset (CMakePresets.json), and prints the time and
# test count of each. Exit status 0 only if every leg passed.
#   tools/test-all.sh            every leg
#   tools/test-all.sh LEG...     those (e.g. test test-clang19)
# The packages come from `sudo tools/deps.sh all`.
set -uo pipefail
cd "$(dirname "$0")/.."

legs=("$@")
if ((${#legs[@]} == 0)); then
    # Clang 14 is the libc++ leg's compiler (everything but the sanitizers and the fuzzer);
    # `test-clang` (Clang 14 with ASan+UBSan) stays a preset, out of the default run for time.
    legs=(test test-clang19 test-release test-libcxx test-aarch64 test-riscv64)
fi

summary=()
total_pass=0
total_fail=0
status=0
for leg in "${legs[@]}"; do
    log="build/logs/${leg}.log"
    mkdir -p build/logs
    echo "=== ${leg}: cmake --workflow --preset ${leg} (log: ${log})"
    start=$(date +%s)
    cmake --workflow --preset "${leg}" 2>&1 | tee "${log}" | grep -E "tests passed|Test +#.*\*\*\*|Error|error:" || true
    rc=${PIPESTATUS[0]}
    seconds=$(($(date +%s) - start))
    line=$(grep -E "tests passed, [0-9]+ tests? failed out of [0-9]+" "${log}" | tail -1)
    if [[ "${line}" =~ ([0-9]+)\ tests?\ failed\ out\ of\ ([0-9]+) ]]; then
        failed=${BASH_REMATCH[1]}
        count=${BASH_REMATCH[2]}
    else
        failed=1  # the leg stopped before its tests (configure or build error)
        count=0
    fi
    passed=$((count - failed))
    ((total_pass += passed, total_fail += failed))
    result=passed
    # A failing test fails the leg even where `cmake --workflow` exits 0 for it (seen with
    # Debian 12's CMake 3.25: a failing test step, exit status 0).
    if ((rc != 0 || failed != 0)); then
        result=FAILED
        status=1
        tail -40 "${log}"
    fi
    summary+=("$(printf '%-14s %-7s %4d s  %4d passed, %d failed' "${leg}" "${result}" "${seconds}" "${passed}" "${failed}")")
done

echo "=== summary"
printf '%s\n' "${summary[@]}"
echo "total: ${total_pass} passed, ${total_fail} failed"
exit ${status}
