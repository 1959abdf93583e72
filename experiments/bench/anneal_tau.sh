#!/usr/bin/env bash
# Does training through a τ schedule towards the greedy limit (--anneal-tau) close the gap
# between the soft policy training optimises and the greedy one the headline returns deploy?
# Prints one line per (domain, method, schedule, seed): greedy and soft J_train / J(avg).
# Usage: experiments/bench/anneal_tau.sh [build/rdfl]   (docs/reproducing.md; ~30 min on 2 cores)
set -uo pipefail
rdfl="${1:-build/rdfl}"
for spec in "toy 0.1" "cancer 0.05" "navigation 0.05"; do
  set -- $spec
  for method in df rdf; do
    for anneal in "" "--anneal-tau $2"; do
      for seed in 0 1 2; do
        if out=$("$rdfl" train --domain "$1" --method "$method" --seed "$seed" $anneal --json 2>/tmp/rdfl_anneal_err.txt); then
          echo "$out" | python3 -c "import json,sys; j=json.load(sys.stdin); d=j['deployed']
print('$1 $method ${anneal:-none} seed $seed', 'greedy', d['greedy']['J_train'], d['greedy']['J_avg'],
      'soft', d['soft']['J_train'], d['soft']['J_avg'])"
        else
          echo "$1 $method ${anneal:-none} seed $seed FAILED: $(head -1 /tmp/rdfl_anneal_err.txt)"
        fi
      done
    done
  done
done
