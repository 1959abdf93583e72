#!/bin/bash
# Times two rdfl binaries (e.g. two commits' builds) alternately with `rdfl bench` at the
# performance targets' sizes — navigation 5·10⁴ pairs (|W| = 21, 1 thread) and 10⁶ pairs
# (|W| = 11, 2 threads) — and prints new/old ratios of the minimum and median times.
# Usage: experiments/bench/compare_binaries.sh OLD_RDFL NEW_RDFL [ROUNDS=5] [OUT=compare.jsonl]
set -euo pipefail
old=$1 new=$2 rounds=${3:-5} out=${4:-compare.jsonl}
: > "$out"
for r in $(seq 1 "$rounds"); do
  for which in old new; do
    bin=$old; [ "$which" = new ] && bin=$new
    for cfg in "112 21 1 3" "500 11 2 1"; do
      set -- $cfg
      "$bin" bench --domain navigation --size "$1" --pw-points "$2" --threads "$3" --repeat "$4" --json 2>/dev/null |
        python3 -c "import json,sys; d=json.load(sys.stdin); print(json.dumps({'round': $r, 'which': '$which',
          'size': $1, 'df': d['df_seconds'], 'rdf': d['rdf_seconds'], 'rss': d['peak_rss_bytes'],
          'df_value': d['df_value'], 'rdf_value': d['rdf_value']}))" >> "$out"
    done
  done
done
python3 - "$out" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
for size in (112, 500):
    for k in ('df', 'rdf'):
        o = sorted(r[k] for r in rows if r['size'] == size and r['which'] == 'old')
        n = sorted(r[k] for r in rows if r['size'] == size and r['which'] == 'new')
        print(f"size {size} {k}: new/old min {n[0] / o[0]:.3f}, median {n[len(n) // 2] / o[len(o) // 2]:.3f}")
same = all(a['rdf_value'] == b['rdf_value'] and a['df_value'] == b['df_value']
           for a in rows for b in rows if a['size'] == b['size'])
print("objective values identical across binaries:", same)
PY
