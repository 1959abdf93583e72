#!/usr/bin/env bash
# docs/writing-a-domain.md followed word for word, as a researcher would: extract the
# files its code blocks are marked with (`<!-- file: NAME -->` before a fence), check they
# are the example (docs/examples/windy-corridor) verbatim, install this build into a
# temporary prefix, build the extracted folder against it with the page's own command
# line (no build type given: the page's CMakeLists must choose Release), then
# gradient-check and train its domain with the *installed* rdfl. Finally the same file
# without RDFL_DEFINE_MODEL_CLASS_SCALARS must fail to build with a message naming the
# macro (docs/writing-a-domain.md says what that link error means).
# Usage: plugin_out_of_tree.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir="$1"
source_dir="$2"
page="$source_dir/docs/writing-a-domain.md"
example="$source_dir/docs/examples/windy-corridor"
work="$(mktemp -d /tmp/rdfl_out_of_tree.XXXXXX)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
folder="$work/windy-corridor"
mkdir -p "$folder"

# Blocks marked with one file name are concatenated in page order, one blank line apart.
awk -v out="$folder" '
  /^<!-- file: [^ ]+ -->$/ { name = $3; want = 1; next }
  want && /^```/ { inblock = 1; want = 0; if (seen[name]++) printf "\n" >> (out "/" name); next }
  inblock && /^```$/ { inblock = 0; next }
  inblock { print >> (out "/" name) }
' "$page"
for f in CMakeLists.txt windy_corridor.cc; do
  test -f "$folder/$f" || { echo "plugin_out_of_tree: $page has no block marked '<!-- file: $f -->'"; exit 1; }
  diff -u "$example/$f" "$folder/$f" || { echo "plugin_out_of_tree: $page's $f is not the example's"; exit 1; }
done
grep -q 'CMAKE_BUILD_TYPE Release' "$folder/CMakeLists.txt"

cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
(cd "$folder" && cmake -S . -B build "${generator[@]}" -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log" &&
  cmake --build build --verbose >"$work/build.log")  # --verbose only prints the commands
grep -q -- '-O3' "$work/build.log" || { echo "plugin_out_of_tree: the page's build is not optimised"; exit 1; }
plugin="$folder/build/librdfl_windy_corridor.so"
test -f "$plugin"

"$prefix/bin/rdfl" --plugin "$plugin" domains | grep -q "^windy-corridor"
"$prefix/bin/rdfl" --plugin "$plugin" gradcheck --domain windy-corridor
"$prefix/bin/rdfl" --plugin "$plugin" train --domain windy-corridor --method rdf --iterations 3 --restarts 1

# A model class whose file forgets RDFL_DEFINE_MODEL_CLASS_SCALARS.
forgot="$work/forgot-define"
mkdir -p "$forgot"
cp "$folder/CMakeLists.txt" "$forgot/"
grep -v '^RDFL_DEFINE_MODEL_CLASS_SCALARS(CorridorModel)$' "$folder/windy_corridor.cc" >"$forgot/windy_corridor.cc"
if cmp -s "$folder/windy_corridor.cc" "$forgot/windy_corridor.cc"; then
  echo "plugin_out_of_tree: the example has no line RDFL_DEFINE_MODEL_CLASS_SCALARS(CorridorModel)"
  exit 1
fi
cmake -S "$forgot" -B "$forgot/build" "${generator[@]}" -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure2.log"
# A sanitized engine does not give its plugins -z defs (cmake/rdflSharedLibrary.cmake): the
# sanitizer runtime's symbols are the host's, so there the build links and only warns.
if grep -q "^RDFL_SANITIZE:BOOL=ON" "$build_dir/CMakeCache.txt"; then
  cmake --build "$forgot/build" >"$work/forgot.log" 2>&1 || true
elif cmake --build "$forgot/build" >"$work/forgot.log" 2>&1; then
  echo "plugin_out_of_tree: a model class without RDFL_DEFINE_MODEL_CLASS_SCALARS built"
  exit 1
fi
grep -q 'TransitionsDefinedBy_RDFL_DEFINE_MODEL_CLASS_SCALARS' "$work/forgot.log" || {
  echo "plugin_out_of_tree: the build error does not name RDFL_DEFINE_MODEL_CLASS_SCALARS:"
  cat "$work/forgot.log"
  exit 1
}
# The page explains that message.
grep -q 'recompile with -fPIC' "$page"
echo "plugin_out_of_tree: ok"
