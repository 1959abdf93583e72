set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig6_delta_cancer.png"
set title "Cancer: training-return loss delta against lambda, ± s.e. (paper Fig 6)"
set xlabel "lambda"
set ylabel "delta"
set grid
set key outside right top box
set logscale x
$d0 << EOD
0.1 1.321501214 0.5575920891
1 1.004813568 0.468926457
10 0.3522960778 0.1656762224
100 0.03339861758 0.03417639207
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "delta(lambda) = J_train(DF) - J_train(RDF)"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig6_delta_cancer.svg"
set title "Cancer: training-return loss delta against lambda, ± s.e. (paper Fig 6)"
set xlabel "lambda"
set ylabel "delta"
set grid
set key outside right top box
set logscale x
$d0 << EOD
0.1 1.321501214 0.5575920891
1 1.004813568 0.468926457
10 0.3522960778 0.1656762224
100 0.03339861758 0.03417639207
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "delta(lambda) = J_train(DF) - J_train(RDF)"
