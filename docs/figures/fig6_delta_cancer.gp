set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig6_delta_cancer.png"
reset
set title "Cancer: training-return loss delta against lambda (paper Fig 6)\npaired by seed, ± s.e."
set xlabel "lambda"
set ylabel "delta"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set logscale x
set arrow 99 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#444444' lw 1
$d0 << EOD
0.1 1.321501214 0.5575920891
1 1.004813568 0.468926457
10 0.3522960778 0.1656762224
100 0.03339861758 0.03417639207
EOD
plot $d0 using 1:2:3 with yerrorlines lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "delta(lambda) = J_train(DF) - J_train(RDF)"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig6_delta_cancer.svg"
reset
set title "Cancer: training-return loss delta against lambda (paper Fig 6)\npaired by seed, ± s.e."
set xlabel "lambda"
set ylabel "delta"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set logscale x
set arrow 99 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#444444' lw 1
$d0 << EOD
0.1 1.321501214 0.5575920891
1 1.004813568 0.468926457
10 0.3522960778 0.1656762224
100 0.03339861758 0.03417639207
EOD
plot $d0 using 1:2:3 with yerrorlines lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "delta(lambda) = J_train(DF) - J_train(RDF)"
