#!/usr/bin/env bash
# Installs what hexcomb needs on Debian 12 (as root), then configures and
# builds it in ./build.  Re-running only installs what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake make g++ libboost-graph-dev libfmt-dev doctest-dev nlohmann-json3-dev libcli11-dev
          libeigen3-dev zlib1g-dev)
# The Python module (python/) and its tests: pybind11 and Debian's python3
# with numpy and meshio (the module is built for an interpreter that has numpy).
packages+=(pybind11-dev python3-dev python3-numpy python3-meshio)
# Optional tools used by some tests when present: gmsh (independent reader and
# quality checker), clang with libFuzzer (bounded fuzz runs in CI).
optional=(gmsh clang libclang-rt-14-dev)
if [[ "${HEXCOMB_NO_OPTIONAL:-0}" != 1 ]]; then packages+=("${optional[@]}"); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "hexcomb setup: installing ${missing[*]}" >&2
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j"$(nproc)"
