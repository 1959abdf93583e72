set terminal pngcairo size 960,1440 font 'Sans,11' noenhanced
set output "docs/figures/fig7_lambda_cancer.png"
set multiplot layout 3,1 title "Cancer (w_train 0.75, P(w) uniform:0.5:1): RDF against lambda, DF and MLE for reference (paper Figs 7, 10)\nmean ± s.e. bands over 3 seeds"
reset
set title "J(w_train)"
set xlabel "lambda"
set ylabel "true return"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set logscale x
$p0d0 << EOD
0.1 13.99504831 7.060915305
100 13.99504831 7.060915305
EOD
$p0d1 << EOD
0.1 8.109888834 7.306660459
100 8.109888834 7.306660459
EOD
$p0d2 << EOD
0.1 12.67354709 6.518091345
1 12.99023474 6.625253407
10 13.64275223 6.898675332
100 13.96164969 7.043287447
EOD
plot $p0d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $p0d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $p0d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#2FBF8F' fs transparent solid 0.18 noborder notitle, \
     $p0d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $p0d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $p0d2 using 1:2 with linespoints lc rgb '#2FBF8F' dt 5 pt 8 ps 1 lw 2 title "rdf"
reset
set title "J(avg) over P(w)"
set xlabel "lambda"
set ylabel "true return"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set logscale x
$p1d0 << EOD
0.1 13.47050509 6.611563633
100 13.47050509 6.611563633
EOD
$p1d1 << EOD
0.1 11.73883597 7.466956842
100 11.73883597 7.466956842
EOD
$p1d2 << EOD
0.1 14.01881802 6.886146259
1 13.95272193 6.785571539
10 12.07920559 5.804882502
100 13.46533508 6.610367837
EOD
plot $p1d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $p1d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $p1d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#2FBF8F' fs transparent solid 0.18 noborder notitle, \
     $p1d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $p1d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $p1d2 using 1:2 with linespoints lc rgb '#2FBF8F' dt 5 pt 8 ps 1 lw 2 title "rdf"
reset
set title "RDF - DF, paired by seed: mean ± s.e. of the per-seed difference"
set xlabel "lambda"
set ylabel "RDF - DF (return)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set logscale x
set arrow 99 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#444444' lw 1
$p2d0 << EOD
0.1 0.5483129303 1.015626634
1 0.4822168441 1.238275218
10 -1.391299504 1.366397855
100 -0.005170014634 0.007221238492
EOD
$p2d1 << EOD
0.1 -1.321501214 0.5575920891
1 -1.004813568 0.468926457
10 -0.3522960778 0.1656762224
100 -0.03339861758 0.03417639207
EOD
plot $p2d0 using 1:2:3 with yerrorlines lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "on J(avg)", \
     $p2d1 using 1:2:3 with yerrorlines lc rgb '#009E73' dt 1 pt 4 ps 1 lw 2 title "on J(w_train)"
unset multiplot
set terminal svg size 960,1440 font 'Sans,11' noenhanced
set output "docs/figures/fig7_lambda_cancer.svg"
set multiplot layout 3,1 title "Cancer (w_train 0.75, P(w) uniform:0.5:1): RDF against lambda, DF and MLE for reference (paper Figs 7, 10)\nmean ± s.e. bands over 3 seeds"
reset
set title "J(w_train)"
set xlabel "lambda"
set ylabel "true return"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set logscale x
$p0d0 << EOD
0.1 13.99504831 7.060915305
100 13.99504831 7.060915305
EOD
$p0d1 << EOD
0.1 8.109888834 7.306660459
100 8.109888834 7.306660459
EOD
$p0d2 << EOD
0.1 12.67354709 6.518091345
1 12.99023474 6.625253407
10 13.64275223 6.898675332
100 13.96164969 7.043287447
EOD
plot $p0d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $p0d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $p0d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#2FBF8F' fs transparent solid 0.18 noborder notitle, \
     $p0d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $p0d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $p0d2 using 1:2 with linespoints lc rgb '#2FBF8F' dt 5 pt 8 ps 1 lw 2 title "rdf"
reset
set title "J(avg) over P(w)"
set xlabel "lambda"
set ylabel "true return"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set logscale x
$p1d0 << EOD
0.1 13.47050509 6.611563633
100 13.47050509 6.611563633
EOD
$p1d1 << EOD
0.1 11.73883597 7.466956842
100 11.73883597 7.466956842
EOD
$p1d2 << EOD
0.1 14.01881802 6.886146259
1 13.95272193 6.785571539
10 12.07920559 5.804882502
100 13.46533508 6.610367837
EOD
plot $p1d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $p1d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $p1d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#2FBF8F' fs transparent solid 0.18 noborder notitle, \
     $p1d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $p1d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $p1d2 using 1:2 with linespoints lc rgb '#2FBF8F' dt 5 pt 8 ps 1 lw 2 title "rdf"
reset
set title "RDF - DF, paired by seed: mean ± s.e. of the per-seed difference"
set xlabel "lambda"
set ylabel "RDF - DF (return)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set logscale x
set arrow 99 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#444444' lw 1
$p2d0 << EOD
0.1 0.5483129303 1.015626634
1 0.4822168441 1.238275218
10 -1.391299504 1.366397855
100 -0.005170014634 0.007221238492
EOD
$p2d1 << EOD
0.1 -1.321501214 0.5575920891
1 -1.004813568 0.468926457
10 -0.3522960778 0.1656762224
100 -0.03339861758 0.03417639207
EOD
plot $p2d0 using 1:2:3 with yerrorlines lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "on J(avg)", \
     $p2d1 using 1:2:3 with yerrorlines lc rgb '#009E73' dt 1 pt 4 ps 1 lw 2 title "on J(w_train)"
unset multiplot
