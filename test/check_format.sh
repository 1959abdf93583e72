#!/usr/bin/env bash
# The `format` test: every C++ source and header of the project is as .clang-format prints
# it, and no line is wider than 110 columns (characters, not bytes: the comments use
# Unicode math). Fix a failure with: clang-format -i <the files it names>.
set -euo pipefail
root="$1"
clang_format="${2:-clang-format}"
cd "$root"
mapfile -t files < <(find core autodiff domains solvers experiments test python docs/examples \
  -type f \( -name '*.cc' -o -name '*.h' \) -not -path '*/build*' | sort)
status=0
if ! "$clang_format" --dry-run --Werror "${files[@]}" 2>/tmp/rdfl_format_$$.txt; then
  grep -o '^[^:]*:[0-9]*:[0-9]*' /tmp/rdfl_format_$$.txt | sort -u -t: -k1,1 | head -20 |
    sed 's/^/not formatted (clang-format -i): /' >&2
  status=1
fi
rm -f /tmp/rdfl_format_$$.txt
python3 - "${files[@]}" <<'PY' || status=1
import sys
bad = [(f, i + 1, len(l.rstrip("\n"))) for f in sys.argv[1:]
       for i, l in enumerate(open(f, encoding="utf-8")) if len(l.rstrip("\n")) > 110]
for f, n, w in bad[:20]:
    print(f"{f}:{n}: {w} columns (at most 110)", file=sys.stderr)
sys.exit(1 if bad else 0)
PY
exit $status
