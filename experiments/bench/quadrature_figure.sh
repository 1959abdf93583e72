#!/bin/sh
# The accuracy-vs-cost figure of docs/performance.md ("P(w) quadrature"): `rdfl quadrature`
# on the four domains (default θ and P(w)), the tables as text and one figure with a panel
# per domain: the relative error of the RDF objective's P(w) term and of its gradient
# against the 64-point Gauss reference, over the preference solves a gradient pays (its
# nodes), one curve per rule. Usage: experiments/bench/quadrature_figure.sh [BUILD] [OUT]
# QUADRATURE_DOMAINS="toy cancer" reruns only those domains (the figure is drawn from every
# domain's .dat in OUT); QUADRATURE_DOMAINS=" " only redraws it.
set -eu
BUILD=${1:-build}
OUT=${2:-docs/performance}
mkdir -p "$OUT"
DOMAINS="toy cancer mountain-car navigation"
for D in ${QUADRATURE_DOMAINS:-$DOMAINS}; do
  "$BUILD/rdfl" quadrature --domain "$D" > "$OUT/quadrature_$D.txt"
  # One block per rule (gnuplot's `index`), rows in node order: nodes, err J, err grad.
  "$BUILD/rdfl" quadrature --domain "$D" --json | python3 -c '
import json, sys
rows = json.load(sys.stdin)["rows"]
for rule in ["trapezoid", "gauss", "clenshaw-curtis", "adaptive"]:
    print("# " + rule + ": nodes rel_err_J rel_err_grad")
    for r in sorted((r for r in rows if r["rule"] == rule and "nodes" in r), key=lambda r: r["nodes"]):
        # An error of exactly 0 has no place on a log axis: floored at 1e-16 (round-off).
        print(r["nodes"], max(r["rel_error_value"], 1e-16), max(r["rel_error_gradient"], 1e-16))
    print("\n")
' > "$OUT/quadrature_$D.dat"
done

gnuplot <<GP
set terminal pngcairo size 1200,1000
set output "$OUT/quadrature_error_vs_solves.png"
set multiplot layout 2,2 title "Relative error of the P(w) term (dashed) and of its gradient (solid) against a 64-point Gauss reference, default theta"
set logscale xy
set format y "%.0e"
set grid
set xlabel "preference solves per gradient (nodes; adaptive: 15 per piece)"
set ylabel "relative error"
set key outside bottom center horizontal maxrows 1 font ",10"
do for [D in "$DOMAINS"] {
  set title D
  f = "$OUT/quadrature_".D.".dat"
  plot f index 0 using 1:3 with linespoints lc 1 pt 7 title "trapezoid", \
       f index 0 using 1:2 with lines lc 1 dt 2 notitle, \
       f index 1 using 1:3 with linespoints lc 2 pt 5 title "gauss", \
       f index 1 using 1:2 with lines lc 2 dt 2 notitle, \
       f index 2 using 1:3 with linespoints lc 3 pt 9 title "clenshaw-curtis", \
       f index 2 using 1:2 with lines lc 3 dt 2 notitle, \
       f index 3 using 1:3 with linespoints lc 4 pt 11 title "adaptive (by --pw-tolerance)", \
       f index 3 using 1:2 with lines lc 4 dt 2 notitle
}
unset multiplot
GP
echo "wrote $OUT/quadrature_*.txt, $OUT/quadrature_*.dat and $OUT/quadrature_error_vs_solves.png"
