#!/usr/bin/env bash
# RDF training with each --pw-schedule against DF, both arms in one run (issue 33): for each
# seed, each domain runs DF and RDF under every schedule of SCHEDULES back to back (drifts in
# load fall on all arms alike), timed by /usr/bin/time; then the summary of
# docs/performance.md ("Training schedules for P(w)"): wall and user-CPU ratios to DF,
# preference solves, and the paired schedule − full differences of the full-rule objective,
# J(avg) and J(w_train).
# Usage: [SCHEDULES="full aggregated multilevel"] [DOMAINS="toy cancer navigation"] [FIRST_SEED=1] \
#        experiments/bench/pw_schedule_seeds.sh [build/rdfl] [OUT_DIR] [SEEDS]
#   (defaults build/rdfl, pw_schedule_out, 10; `full` must be among SCHEDULES for the deltas).
#   Lines are appended to OUT_DIR/times.txt, so FIRST_SEED resumes a run; remove OUT_DIR to start afresh.
set -uo pipefail
rdfl="$(realpath "${1:-build/rdfl}")"
out="${2:-pw_schedule_out}"
seeds="${3:-10}"
schedules="${SCHEDULES:-full aggregated multilevel}"
domains="${DOMAINS:-toy cancer navigation}"
first="${FIRST_SEED:-1}"
here="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$out"
touch "$out/times.txt"
for seed in $(seq "$first" $((first + seeds - 1))); do
  for dom in $domains; do
    extra=()
    [[ $dom == navigation ]] && extra=(--domain-option size=112 --iterations 30 --restarts 1)
    /usr/bin/time -f "$dom df - $seed %e %U %M" -a -o "$out/times.txt" "$rdfl" train --method df --lambda 1 \
      --domain $dom --seed "$seed" "${extra[@]}" --out "$out/$dom.df.$seed.json" > /dev/null
    for s in $schedules; do
      /usr/bin/time -f "$dom rdf $s $seed %e %U %M" -a -o "$out/times.txt" "$rdfl" train --method rdf \
        --pw-schedule $s --lambda 1 --domain $dom --seed "$seed" "${extra[@]}" --out "$out/$dom.rdf-$s.$seed.json" > /dev/null
    done
  done
done
python3 "$here/summarise_pw_schedule.py" "$out"
