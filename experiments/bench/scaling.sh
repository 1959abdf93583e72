#!/bin/sh
# The scaling measurements of docs/performance.md: rdfl bench over navigation sizes
# (10³ … 10⁶ state-action pairs, |W| = 11) and over |W| at 5·10⁴ pairs, reuse on and
# off, then the gnuplot figures. Usage: experiments/bench/scaling.sh [BUILD] [OUT] [MAX_SIZE]
set -eu
BUILD=${1:-build}
OUT=${2:-docs/performance}
MAX=${3:-500}
mkdir -p "$OUT"
# The fastest of --repeat fresh objectives: the first gradient of a process also pays
# for first-touching its memory (page faults), which later gradients do not.
bench() { "$BUILD/rdfl" bench --domain navigation --json --repeat "$REPEAT" "$@"; }
field() { python3 -c "import json,sys; j=json.load(sys.stdin); print(' '.join(str(eval(e, {}, {'j': j})) for e in sys.argv[1:]))" "$@"; }

# One thread throughout, so the growth with size is not mixed with parallel speed-up.
echo "# N state_actions df_s rdf_s (straightforward) df_s rdf_s (reuse, nearby LU) df_s rdf_s (reuse, ILU(0)) peak_rss_bytes(ILU)" > "$OUT/size.dat"
for N in 16 32 56 112 224 354 500; do
  [ "$N" -le "$MAX" ] || continue
  REPEAT=3; [ "$N" -le 112 ] || REPEAT=2
  plain="NaN NaN"
  if [ "$N" -le 224 ]; then plain=$(bench --size "$N" --pw-points 11 --straightforward | field "j['df_seconds']" "j['rdf_seconds']"); fi
  lu=$(bench --size "$N" --pw-points 11 --preconditioner nearby-lu | field "j['df_seconds']" "j['rdf_seconds']")
  ilu=$(bench --size "$N" --pw-points 11 --preconditioner ilu0 | field "j['state_actions']" "j['df_seconds']" "j['rdf_seconds']" "j['peak_rss_bytes']")
  set -- $ilu
  echo "$N $1 $plain $lu $2 $3 $4" >> "$OUT/size.dat"
done

REPEAT=3
echo "# pw_points rdf_s(straightforward) rdf_s(reuse, 1 thread) rdf_s(reuse, 2 threads) df_s(reuse)" > "$OUT/pw.dat"
for K in 1 3 5 11 21 41; do
  a=$(bench --size 112 --pw-points "$K" --straightforward | field "j['rdf_seconds']")
  b=$(bench --size 112 --pw-points "$K" | field "j['rdf_seconds']" "j['df_seconds']")
  c=$(bench --size 112 --pw-points "$K" --threads 2 | field "j['rdf_seconds']")
  set -- $b
  echo "$K $a $1 $c $2" >> "$OUT/pw.dat"
done

gnuplot <<GP
set terminal pngcairo size 800,560
set logscale xy
set grid
set fit quiet
set fit logfile "/dev/null"
set key top left
set output "$OUT/time_vs_size.png"
set title "One gradient on navigation (|W| = 11, lambda = 1, 1 thread)"
set xlabel "state-action pairs"
set ylabel "seconds (cold)"
f(x) = c * x * log(x)
c = 1e-6
fit [x=1e4:*] f(x) "$OUT/size.dat" using 2:8 via c
plot "$OUT/size.dat" using 2:3 with linespoints title "DF, straightforward", \
     "" using 2:4 with linespoints title "RDF, straightforward", \
     "" using 2:6 with linespoints title "RDF, reuse with nearby LU", \
     "" using 2:7 with linespoints title "DF, reuse with ILU(0) (default)", \
     "" using 2:8 with linespoints title "RDF, reuse with ILU(0) (default)", \
     f(x) with lines dashtype 2 title "c n log n (fit to RDF, ILU(0))"
set output "$OUT/time_vs_pw.png"
unset logscale y
set logscale x
set title "RDF gradient vs |W| at 5·10^4 state-action pairs"
set xlabel "|W| (P(w) quadrature points; + lambda term)"
plot "$OUT/pw.dat" using 1:2 with linespoints title "straightforward, 1 thread", \
     "" using 1:3 with linespoints title "reuse, 1 thread", \
     "" using 1:4 with linespoints title "reuse, 2 threads", \
     "" using 1:5 with lines dashtype 2 title "DF (reuse)"
GP
echo "wrote $OUT/size.dat, $OUT/pw.dat and the PNG figures"
