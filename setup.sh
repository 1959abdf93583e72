#!/usr/bin/env bash
# Installs rdfl's build dependencies on Debian 12 (run as root), configures and builds
# into build/ (Release). Usage:
#   ./setup.sh            install, build
#   ./setup.sh --test     install, build, run every test through ctest
#   ./setup.sh --sanitize install, build the tests with ASan + UBSan into build-sanitize/
#                         and run them (CI runs this after --test; docs/reliability.md)
#   ./setup.sh --no-build install only
set -euo pipefail
cd "$(dirname "$0")"
packages=(build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libceres-dev libsuitesparse-dev libboost-program-options-dev
  doctest-dev nlohmann-json3-dev gnuplot-nox libbenchmark-dev
  openmpi-bin libopenmpi-dev  # MPI sweeps (docs/distributed.md)
  clang libclang-rt-dev       # clang: the libFuzzer harnesses (test/fuzz)
  clang-format                # the `format` test (.clang-format, test/check_format.sh)
  python3-torch               # rdfl.torch (python/rdfl/torch.py, python/tests/test_torch.py)
  pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest)  # `import rdfl` (docs/python.md)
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
  ""|--test|--sanitize|--no-build) ;;
  *) echo "setup.sh: unknown option '$mode' (accepted: --test, --sanitize, --no-build)" >&2; exit 2 ;;
esac
[[ "$mode" == "--no-build" ]] && exit 0
if [[ "$mode" == "--sanitize" ]]; then
  # Every unit test under AddressSanitizer + UndefinedBehaviorSanitizer (benchmarks off;
  # fuzz_short is skipped: the fuzzers are sanitized builds of their own; so are the
  # documented jobs (doc_commands) and the statistical numerics sweeps (gradcheck over 800
  # points, every domain option value): they test numbers, which the normal suite checks,
  # and cost minutes each under ASan; the code they run is covered by the other tests).
  # The Python module is instrumented too; its test python_asan preloads the ASan runtime into
  # the uninstrumented interpreter (docs/python.md, "Sanitizers").
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DRDFL_SANITIZE=ON \
    -DRDFL_BUILD_BENCHMARKS=OFF
  cmake --build build-sanitize --parallel "$(nproc)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure --parallel "$(nproc)" \
      -E "fuzz_short|doc_commands|gradcheck sweep|domain options: every"
  exit 0
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)"
if [[ "$mode" == "--test" ]]; then
  ctest --test-dir build --output-on-failure --parallel "$(nproc)"
fi
