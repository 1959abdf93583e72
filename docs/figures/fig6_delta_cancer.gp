set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "/tmp/repro-docs3/figures/fig6_delta_cancer.png"
set title "Cancer: training-return loss delta against lambda, ± s.e. (paper Fig 6)"
set xlabel "lambda"
set ylabel "delta"
set grid
set key outside right top box
set logscale x
$d0 << EOD
0.1 1.310192684 0.628117022
1 0.8989731927 0.43981496
10 -0.2211190741 0.1869187853
100 -0.01938722353 0.07588723037
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "delta(lambda) = J_train(DF) - J_train(RDF)"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "/tmp/repro-docs3/figures/fig6_delta_cancer.svg"
set title "Cancer: training-return loss delta against lambda, ± s.e. (paper Fig 6)"
set xlabel "lambda"
set ylabel "delta"
set grid
set key outside right top box
set logscale x
$d0 << EOD
0.1 1.310192684 0.628117022
1 0.8989731927 0.43981496
10 -0.2211190741 0.1869187853
100 -0.01938722353 0.07588723037
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "delta(lambda) = J_train(DF) - J_train(RDF)"
