#!/usr/bin/env bash
# `cmake --install` puts an importable rdfl package into the prefix: install this build
# into a temporary prefix, import rdfl from there (not from the build tree) with the
# interpreter it was built for, and check it uses the installed librdfl.so.
# Usage: install_test.sh BUILD_DIR PYTHON PACKAGE_DIR_RELATIVE_TO_PREFIX
set -euo pipefail
build_dir="$1" python="$2" package_dir="$3"
work="$(mktemp -d /tmp/rdfl_python_install.XXXXXX)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/$package_dir/rdfl/__init__.py"
cd "$work"
PYTHONPATH="$work/prefix/$package_dir" "$python" - "$work/prefix" <<'PY'
import os, sys
import rdfl
prefix = sys.argv[1]
assert rdfl.__file__.startswith(prefix), rdfl.__file__
maps = open("/proc/self/maps").read()
assert os.path.join(prefix, "lib") in maps and "librdfl.so" in maps, "the installed librdfl.so is not the one loaded"
assert rdfl.gradcheck(rdfl.Domain("file"))["ok"]
print("python install: ok")
PY
