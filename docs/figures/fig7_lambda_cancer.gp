set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "/tmp/repro-docs3/figures/fig7_lambda_cancer.png"
set title "Cancer (w_train 0.75, P(w) uniform:0.5:1): RDF vs lambda, mean ± std over 3 seeds (paper Figs 7, 10)"
set xlabel "lambda"
set ylabel "true return"
set grid
set key outside right top box
set logscale x
$d0 << EOD
0.1 12.51295507 11.15072622
1 12.92417456 11.41866935
10 14.04426682 12.29803217
100 13.84253497 12.10046412
EOD
$d1 << EOD
0.1 13.95790267 11.87137865
1 14.00041528 11.79538944
10 12.03999888 10.02024475
100 13.43785197 11.43421536
EOD
$d2 << EOD
0.1 13.82314775
100 13.82314775
EOD
$d3 << EOD
0.1 13.45660329
100 13.45660329
EOD
$d4 << EOD
0.1 8.109888834
100 8.109888834
EOD
$d5 << EOD
0.1 11.73883597
100 11.73883597
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "RDF J(w_train)", $d1 using 1:2:3 with yerrorlines lw 2 title "RDF J(avg)", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df J(w_train)", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df J(avg)", $d4 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle J(w_train)", $d5 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle J(avg)"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "/tmp/repro-docs3/figures/fig7_lambda_cancer.svg"
set title "Cancer (w_train 0.75, P(w) uniform:0.5:1): RDF vs lambda, mean ± std over 3 seeds (paper Figs 7, 10)"
set xlabel "lambda"
set ylabel "true return"
set grid
set key outside right top box
set logscale x
$d0 << EOD
0.1 12.51295507 11.15072622
1 12.92417456 11.41866935
10 14.04426682 12.29803217
100 13.84253497 12.10046412
EOD
$d1 << EOD
0.1 13.95790267 11.87137865
1 14.00041528 11.79538944
10 12.03999888 10.02024475
100 13.43785197 11.43421536
EOD
$d2 << EOD
0.1 13.82314775
100 13.82314775
EOD
$d3 << EOD
0.1 13.45660329
100 13.45660329
EOD
$d4 << EOD
0.1 8.109888834
100 8.109888834
EOD
$d5 << EOD
0.1 11.73883597
100 11.73883597
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "RDF J(w_train)", $d1 using 1:2:3 with yerrorlines lw 2 title "RDF J(avg)", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df J(w_train)", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df J(avg)", $d4 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle J(w_train)", $d5 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle J(avg)"
