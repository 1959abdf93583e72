#!/usr/bin/env bash
# The example plugin (docs/examples/windy-corridor) built the way a researcher would:
# install this build into a temporary prefix, configure and build the example against
# it with find_package(rdfl), then gradient-check and train its domain with the
# *installed* rdfl. Usage: plugin_out_of_tree.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir="$1"
source_dir="$2"
work="$(mktemp -d /tmp/rdfl_out_of_tree.XXXXXX)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$source_dir/docs/examples/windy-corridor" -B "$work/build" "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log"
cmake --build "$work/build" >"$work/build.log"
plugin="$work/build/librdfl_windy_corridor.so"
test -f "$plugin"

"$prefix/bin/rdfl" --plugin "$plugin" domains | grep -q "^windy-corridor"
"$prefix/bin/rdfl" --plugin "$plugin" gradcheck --domain windy-corridor
"$prefix/bin/rdfl" --plugin "$plugin" train --domain windy-corridor --method rdf --iterations 3 --restarts 1
echo "plugin_out_of_tree: ok"
