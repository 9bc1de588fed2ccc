#!/usr/bin/env bash
# Installs the Debian 12 packages sensegraph builds with (only those missing), then configures
# and builds the given CMake preset (default: release). Used by main.sh and test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"

packages=(cmake g++ pkg-config libode-dev libeigen3-dev libimgui-dev libglfw3-dev libosmesa6-dev
  libgraphviz-dev graphviz liburdfdom-dev libtinyxml2-dev libassimp-dev nlohmann-json3-dev libpng-dev libcairo2-dev
  python3 python3-glad xvfb xauth libgtest-dev libbenchmark-dev parallel slurm-wlm munge)
# libFuzzer comes with clang's runtime (the fuzz preset only).
[ "$preset" = fuzz ] && packages+=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

# ccache where the machine has it (a rebuild after a small change is then mostly cache hits);
# CMake reads these when it configures a new build folder.
if command -v ccache >/dev/null; then
  export CMAKE_C_COMPILER_LAUNCHER=ccache CMAKE_CXX_COMPILER_LAUNCHER=ccache
fi
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
