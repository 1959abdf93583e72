"""The summary of experiments/bench/pw_schedule_seeds.sh: OUT_DIR/times.txt (one /usr/bin/time
line per command: domain, method, schedule, seed, wall s, user s, peak KB) and the train
JSONs beside it. Means over seeds ± their standard error; Δ paired by seed."""
import collections
import json
import math
import sys
rows = collections.defaultdict(dict)
for line in open(sys.argv[1] + '/times.txt'):
    parts = line.split()
    if len(parts) != 7: continue
    dom, method, sched, seed, wall, user, rss = parts
    arm = 'df' if method == 'df' else 'rdf-' + sched
    rows[(dom, int(seed))][arm] = dict(wall=float(wall), user=float(user), rss=int(rss))
    f = f'{sys.argv[1]}/{dom}.{arm}.{seed}.json'
    j = json.load(open(f))
    rows[(dom, int(seed))][arm].update(J_avg=j['J_avg'], J_train=j['J_train'], obj=j.get('objective_full_rule'),
                                        solves=j.get('preference_solves'))
def mse(xs):
    n = len(xs); m = sum(xs) / n
    se = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1) / n) if n > 1 else float('nan')
    return m, se
for dom in ['toy', 'cancer', 'navigation']:
    seeds = sorted(s for d, s in rows if d == dom and len(rows[(d, s)]) == 3)
    if not seeds: continue
    print(f'## {dom}: {len(seeds)} seeds')
    for arm in ['df', 'rdf-full', 'rdf-aggregated']:
        R = [rows[(dom, s)][arm] for s in seeds]
        wall = mse([r['wall'] for r in R]); user = mse([r['user'] for r in R])
        ratio_w = [rows[(dom, s)][arm]['wall'] / rows[(dom, s)]['df']['wall'] for s in seeds]
        ratio_u = [rows[(dom, s)][arm]['user'] / rows[(dom, s)]['df']['user'] for s in seeds]
        print(f'{arm:15s} wall {wall[0]:.2f}±{wall[1]:.2f} s  user {user[0]:.2f} s  RDF/DF wall {min(ratio_w):.2f}-{max(ratio_w):.2f} (mean {sum(ratio_w)/len(ratio_w):.2f})  '
              f'user {min(ratio_u):.2f}-{max(ratio_u):.2f}  solves {sum(r["solves"] or 0 for r in R)/len(R):.0f}  '
              f'obj {mse([r["obj"] for r in R])[0] if R[0]["obj"] is not None else float("nan"):.6g}  J_avg {mse([r["J_avg"] for r in R])[0]:.6g}  J_train {mse([r["J_train"] for r in R])[0]:.6g}  peakRSS {max(r["rss"] for r in R)/1024:.0f} MB')
    for key in ['obj', 'J_avg', 'J_train']:
        d = [rows[(dom, s)]['rdf-aggregated'][key] - rows[(dom, s)]['rdf-full'][key] for s in seeds]
        m, se = mse(d)
        print(f'  paired aggregated - full {key}: {m:+.4g} ± {se:.2g}  (min {min(d):+.3g}, max {max(d):+.3g}; equal on {sum(abs(x) < 1e-9 for x in d)} seeds)')
