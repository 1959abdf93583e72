#!/usr/bin/env bash
# docs/examples/linear-point built as a researcher would: install this build into a
# temporary prefix and build the example folder against it with its own CMakeLists (no
# build type given: it must choose Release), so the example needs only installed headers.
# The built module must define the example's two entry points.
# Usage: linear_point_out_of_tree.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir="$1"
source_dir="$2"
work="$(mktemp -d /tmp/rdfl_linear_point.XXXXXX)"
trap 'rm -rf "$work"' EXIT
cp -r "$source_dir/docs/examples/linear-point" "$work/linear-point"
cmake --install "$build_dir" --prefix "$work/prefix" >"$work/install.log"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
(cd "$work/linear-point" && cmake -S . -B build "${generator[@]}" -DCMAKE_PREFIX_PATH="$work/prefix" \
  >"$work/configure.log" && cmake --build build --verbose >"$work/build.log")
grep -q -- '-O3' "$work/build.log" || { echo "linear_point_out_of_tree: the build is not optimised"; exit 1; }
module="$work/linear-point/build/librdfl_linear_point.so"
test -f "$module"
# nm into a file first: `nm | grep -q` under pipefail fails when grep exits early (SIGPIPE).
nm -C --defined-only "$module" >"$work/symbols.txt"
for symbol in 'linear_point::MakeLinearPointProblem()' 'linear_point::MakeLinearPointModel()' 'rdfl_plugin_info'; do
  grep -qF "$symbol" "$work/symbols.txt" ||
    { echo "linear_point_out_of_tree: no $symbol"; exit 1; }
done
# The module is a plugin: rdfl loads it and gradient-checks its LQR domain.
"$build_dir/rdfl" gradcheck --plugin "$module" --domain linear-point --objective rdf >"$work/gradcheck.log" ||
  { cat "$work/gradcheck.log"; echo "linear_point_out_of_tree: gradcheck of the plugin failed"; exit 1; }
echo "linear_point_out_of_tree: built against the installed rdfl, loaded and gradient-checked"
