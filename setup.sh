#!/usr/bin/env bash
# Installs rdfl's build dependencies on Debian 12 (run as root), configures and builds
# into build/ (Release). Usage:
#   ./setup.sh            install, build the `rdfl` command (what the main job needs)
#   ./setup.sh --all      install, build everything (tests, benchmarks, plugins, Python module)
#   ./setup.sh --test     install, build everything, run every test through ctest
#   ./setup.sh --sanitize install, build the tests with ASan + UBSan into build-sanitize/
#                         and run the tests they add value to (CI runs this after --test;
#                         docs/reliability.md, "Which tests run where")
#   ./setup.sh --no-build install only
# Each build and test step prints its wall time ("setup: <phase> took N s") and appends it
# to <build dir>/phase-times.tsv; a test step leaves the per-test times, slowest first, in
# <build dir>/test-times.tsv.
set -euo pipefail
cd "$(dirname "$0")"
packages=(build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libceres-dev libsuitesparse-dev libboost-program-options-dev
  doctest-dev nlohmann-json3-dev gnuplot-nox libbenchmark-dev
  openmpi-bin libopenmpi-dev  # MPI sweeps (docs/distributed.md)
  clang libclang-rt-dev       # clang: the libFuzzer harnesses (test/fuzz)
  clang-format                # the `format` test (.clang-format, test/check_format.sh)
  pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest)  # `import rdfl` (docs/python.md)
mode="${1:-}"
case "$mode" in
  ""|--all|--test|--sanitize|--no-build) ;;
  *) echo "setup.sh: unknown option '$mode' (accepted: --all, --test, --sanitize, --no-build)" >&2; exit 2 ;;
esac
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
[[ "$mode" == "--no-build" ]] && exit 0

# phase DIR NAME COMMAND...: runs COMMAND, prints and records its wall time.
phase() {
  local dir="$1" name="$2" start rc=0
  shift 2
  start=$(date +%s)
  "$@" || rc=$?
  local seconds=$(($(date +%s) - start))
  echo "setup: $name took $seconds s$( ((rc)) && echo " (failed, exit $rc)")" >&2
  mkdir -p "$dir" && printf '%s\t%s\t%s\n' "$name" "$seconds" "$rc" >> "$dir/phase-times.tsv"
  return "$rc"
}

# run_tests DIR CTEST-ARGS...: ctest with a JUnit report, then DIR/test-times.tsv from it.
run_tests() {
  local dir="$1" rc=0
  shift
  ctest --test-dir "$dir" --output-on-failure --parallel "$(nproc)" --output-junit "$PWD/$dir/test-results.xml" \
    "$@" || rc=$?
  if [[ -f "$dir/test-results.xml" ]]; then
    /usr/bin/python3 - "$dir/test-results.xml" > "$dir/test-times.tsv" <<'EOF' || true
import sys, xml.etree.ElementTree as ET
cases = [(float(c.get("time", 0)), c.get("name"), c.get("status", "")) for c in ET.parse(sys.argv[1]).iter("testcase")]
print("seconds\tstatus\ttest")
for t, name, status in sorted(cases, reverse=True):
    print(f"{t:.2f}\t{status}\t{name}")
EOF
  fi
  return "$rc"
}

cmake_configure() { cmake -S . -B "$@" -G Ninja -DCMAKE_BUILD_TYPE=Release; }

if [[ "$mode" == "--sanitize" ]]; then
  # The tests ASan/UBSan add value to: every test but those labelled `statistical` (many
  # random points, checking numbers the normal phase checks), `end_to_end` (long runs of
  # the binary), `docs` (the documented jobs) and `own_build` (the libFuzzer harnesses,
  # sanitized builds of their own). Benchmarks are not built. The Python module is
  # instrumented too; its test python_asan preloads the ASan runtime into the
  # uninstrumented interpreter (docs/python.md, "Sanitizers").
  rm -f build-sanitize/phase-times.tsv
  cmake_configure build-sanitize -DRDFL_SANITIZE=ON -DRDFL_BUILD_BENCHMARKS=OFF
  phase build-sanitize "sanitized build" cmake --build build-sanitize --parallel "$(nproc)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    phase build-sanitize "sanitized tests" run_tests build-sanitize -LE '^(statistical|end_to_end|docs|own_build)$'
  exit 0
fi
rm -f build/phase-times.tsv
cmake_configure build
if [[ -z "$mode" ]]; then
  phase build "build of rdfl" cmake --build build --parallel "$(nproc)" --target rdfl
  echo "setup: built build/rdfl; the tests, benchmarks, plugins and Python module: ./setup.sh --all" >&2
  exit 0
fi
phase build "build" cmake --build build --parallel "$(nproc)"
if [[ "$mode" == "--test" ]]; then
  phase build "tests" run_tests build
fi
