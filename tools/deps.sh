#!/usr/bin/env bash
# Installs, on Debian 12, the packages cxform's builds need, skipping those already installed.
#   tools/deps.sh main   what the main job needs (`cmake --workflow --preset demo`)
#   tools/deps.sh all    that, plus every test leg's (tools/test-all.sh)
# Needs root (apt-get); the README runs it with sudo. README.md, "Dependencies", says what each
# package is for.
set -euo pipefail

# cxform-bake (the main job) parses its command line with CLI11 and reads glTF with tinygltf
# (which needs nlohmann/json): header-only Debian packages.
main=(g++ cmake ninja-build libcli11-dev libtinygltf-dev nlohmann-json3-dev)
all=("${main[@]}" pkg-config clang catch2 libmpfr-dev libgmp-dev libeigen3-dev libglm-dev
     libbenchmark-dev libtinyobjloader-dev
     gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi
     libclang-rt-14-dev libfuzzer-14-dev
     clang-19 libclang-rt-19-dev
     libc++-dev libc++abi-dev
     g++-aarch64-linux-gnu g++-riscv64-linux-gnu qemu-user
     lib32gcc-12-dev lib32stdc++-12-dev libc6-dev-i386)

case "${1:-}" in
    main) wanted=("${main[@]}") ;;
    all) wanted=("${all[@]}") ;;
    *) echo "usage: tools/deps.sh main|all" >&2; exit 2 ;;
esac

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

missing=()
for p in "${wanted[@]}"; do
    installed "$p" || missing+=("$p")
done
# Boost.Hana (tests, examples): libboost-dev (1.74) and libboost1.81-dev conflict; either will do.
if [[ "$1" == all ]] && ! installed libboost-dev && ! installed libboost1.81-dev; then
    missing+=(libboost-dev)
fi
if ((${#missing[@]} == 0)); then
    echo "tools/deps.sh $1: every package is installed"
    exit 0
fi
if ((EUID != 0)); then
    echo "tools/deps.sh: installing ${missing[*]} needs root: run it with sudo" >&2
    exit 1
fi
echo "tools/deps.sh $1: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
