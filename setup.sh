#!/usr/bin/env bash
# Installs rdfl's build dependencies on Debian 12 (run as root), configures and builds
# into build/ (Release). Usage:
#   ./setup.sh            install, build
#   ./setup.sh --test     install, build, run every test through ctest
#   ./setup.sh --no-build install only
set -euo pipefail
cd "$(dirname "$0")"
packages=(build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libceres-dev libsuitesparse-dev libboost-program-options-dev
  doctest-dev nlohmann-json3-dev gnuplot-nox libbenchmark-dev openmpi-bin libopenmpi-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
mode="${1:-}"
case "$mode" in
  ""|--test|--no-build) ;;
  *) echo "setup.sh: unknown option '$mode' (accepted: --test, --no-build)" >&2; exit 2 ;;
esac
[[ "$mode" == "--no-build" ]] && exit 0
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)"
if [[ "$mode" == "--test" ]]; then
  ctest --test-dir build --output-on-failure --parallel "$(nproc)"
fi
