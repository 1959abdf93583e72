#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang (test/fuzz/CMakeLists.txt) into BUILD_DIR and
# runs each for SECONDS on a scratch copy of its checked-in corpus, reporting executions
# and coverage. Exits non-zero on any finding (crash, sanitizer report, leak, timeout,
# out-of-memory); libFuzzer leaves the input as BUILD_DIR/findings/<harness>/crash-*.
# Usage: run_fuzzers.sh BUILD_DIR SECONDS [HARNESS ...]   (default: all four)
# RDFL_FUZZ_SEED=S fixes libFuzzer's random seed (ctest's fuzz_short uses 1, so a test
# run explores the same inputs first each time); unset, libFuzzer picks one.
set -euo pipefail
build_dir="$1"
seconds="$2"
shift 2
harnesses=("$@")
((${#harnesses[@]})) || harnesses=(pw_spec config matrix_market sweep_rows)
here="$(cd "$(dirname "$0")" && pwd)"
cxx="${RDFL_FUZZ_CXX:-$(command -v clang++ || command -v clang++-14 || true)}"
if [[ -z "$cxx" ]]; then
  echo "run_fuzzers: clang++ not found (install clang and libclang-rt-dev; ./setup.sh does)" >&2
  exit 2
fi
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$here" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
  >"$build_dir.configure.log" 2>&1 || { cat "$build_dir.configure.log" >&2; exit 1; }
cmake --build "$build_dir" --parallel "$(nproc)" >"$build_dir.build.log" 2>&1 || { tail -40 "$build_dir.build.log" >&2; exit 1; }
status=0
for h in "${harnesses[@]}"; do
  scratch="$build_dir/corpus/$h"
  findings="$build_dir/findings/$h"
  rm -rf "$scratch" "$findings"
  mkdir -p "$scratch" "$findings"
  log="$build_dir/$h.log"
  # New inputs go to the scratch folder; the checked-in corpus is read, never written.
  max_len=4096
  [[ "$h" == sweep_rows ]] && max_len=16384  # a manifest line and a few rows of a real sweep
  if "$build_dir/fuzz_$h" "$scratch" "$here/corpus/$h" -max_total_time="$seconds" -max_len="$max_len" \
      -timeout=10 -rss_limit_mb=2048 -seed="${RDFL_FUZZ_SEED:-0}" -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1; then
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    cov=$(grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$log" | tail -1 | grep -o 'cov: [0-9]*' || echo 'cov: ?')
    ft=$(grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$log" | tail -1 | grep -o 'ft: [0-9]*' || echo 'ft: ?')
    echo "fuzz_$h: ${seconds} s, $execs executions, $cov edges, $ft features, corpus $(ls "$scratch" | wc -l) new inputs: no finding"
  else
    echo "fuzz_$h: FINDING (log: $log, input: $(ls "$findings" | head -1))" >&2
    grep -E 'ERROR|SUMMARY|fuzz_[a-z_]+:' "$log" | head -5 >&2
    status=1
  fi
done
exit "$status"
