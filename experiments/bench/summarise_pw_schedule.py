"""The summary of experiments/bench/pw_schedule_seeds.sh: OUT_DIR/times.txt (one /usr/bin/time
line per command: domain, method, schedule, seed, wall s, user s, peak KB) and the train
JSONs beside it (a failed command's line is skipped; a later line of the same arm and seed
replaces an earlier one). Means over the seeds that ran every arm; Δ is schedule − full, paired by
seed, ± its paired standard error; RDF/DF ratios per seed, min–max (mean). `regret s` is the
share of the command outside Train (the row's regret object, mostly its worst-case search,
plus start-up and output): wall − the JSON's `seconds`."""
import collections
import json
import math
import sys
rows = collections.defaultdict(dict)
arms_seen = []
failed = False  # /usr/bin/time writes "Command exited with non-zero status N" before a failed run's line
for line in open(sys.argv[1] + '/times.txt'):
    parts = line.split()
    if line.startswith('Command exited') or line.startswith('Command terminated'):
        failed = True
        continue
    if len(parts) != 7 or failed:
        failed = False
        continue
    dom, method, sched, seed, wall, user, rss = parts
    arm = 'df' if method == 'df' else 'rdf-' + sched
    if arm not in arms_seen: arms_seen.append(arm)
    f = f'{sys.argv[1]}/{dom}.{arm}.{seed}.json'
    try:
        j = json.load(open(f))
    except (OSError, ValueError):
        continue
    rows[(dom, int(seed))][arm] = dict(wall=float(wall), user=float(user), rss=int(rss), J_avg=j['J_avg'],
                                       J_train=j['J_train'], obj=j.get('objective_full_rule'),
                                       solves=j.get('preference_solves'), train_s=j.get('seconds'))
def mse(xs):
    n = len(xs); m = sum(xs) / n
    se = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1) / n) if n > 1 else float('nan')
    return m, se
for dom in ['toy', 'cancer', 'navigation']:
    arms = [a for a in arms_seen if any(a in rows[k] for k in rows if k[0] == dom)]
    seeds = sorted(s for d, s in rows if d == dom and all(a in rows[(d, s)] for a in arms))
    if not seeds: continue
    print(f'## {dom}: {len(seeds)} seeds {seeds}')
    for arm in arms:
        R = [rows[(dom, s)][arm] for s in seeds]
        wall = mse([r['wall'] for r in R]); user = mse([r['user'] for r in R])
        outside = mse([r['wall'] - r['train_s'] for r in R])
        ratio_w = [rows[(dom, s)][arm]['wall'] / rows[(dom, s)]['df']['wall'] for s in seeds]
        ratio_u = [rows[(dom, s)][arm]['user'] / rows[(dom, s)]['df']['user'] for s in seeds]
        obj = mse([r['obj'] for r in R])[0] if R[0]['obj'] is not None else float('nan')
        print(f'{arm:15s} wall {wall[0]:.2f}±{wall[1]:.2f} s  outside Train {outside[0]:.2f} s  user {user[0]:.2f} s  '
              f'RDF/DF wall {min(ratio_w):.2f}-{max(ratio_w):.2f} (mean {sum(ratio_w)/len(ratio_w):.2f})  '
              f'user {min(ratio_u):.2f}-{max(ratio_u):.2f} (mean {sum(ratio_u)/len(ratio_u):.2f})  '
              f'solves {sum(r["solves"] or 0 for r in R)/len(R):.0f}  obj {obj:.6g}  '
              f'J_avg {mse([r["J_avg"] for r in R])[0]:.6g}  J_train {mse([r["J_train"] for r in R])[0]:.6g}  '
              f'peakRSS {max(r["rss"] for r in R)/1024:.0f} MB')
    for arm in arms:
        if arm in ('df', 'rdf-full') or 'rdf-full' not in arms: continue
        for key in ['obj', 'J_avg', 'J_train']:
            d = [rows[(dom, s)][arm][key] - rows[(dom, s)]['rdf-full'][key] for s in seeds]
            m, se = mse(d)
            print(f'  paired {arm[4:]} - full {key}: {m:+.4g} ± {se:.2g}  (min {min(d):+.3g}, max {max(d):+.3g}; '
                  f'equal on {sum(abs(x) < 1e-9 for x in d)} seeds)')
