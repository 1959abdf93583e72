set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig7_lambda_cancer.png"
set title "Cancer (w_train 0.75, P(w) uniform:0.5:1): RDF vs lambda, mean ± std over 3 seeds (paper Figs 7, 10)"
set xlabel "lambda"
set ylabel "true return"
set grid
set key outside right top box
set logscale x
$d0 << EOD
0.1 12.67354709 11.28966538
1 12.99023474 11.47527551
10 13.64275223 11.94885618
100 13.96164969 12.19933171
EOD
$d1 << EOD
0.1 14.01881802 11.92715519
1 13.95272193 11.75295466
10 12.07920559 10.05435143
100 13.46533508 11.44949295
EOD
$d2 << EOD
0.1 13.99504831
100 13.99504831
EOD
$d3 << EOD
0.1 13.47050509
100 13.47050509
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
set output "docs/figures/fig7_lambda_cancer.svg"
set title "Cancer (w_train 0.75, P(w) uniform:0.5:1): RDF vs lambda, mean ± std over 3 seeds (paper Figs 7, 10)"
set xlabel "lambda"
set ylabel "true return"
set grid
set key outside right top box
set logscale x
$d0 << EOD
0.1 12.67354709 11.28966538
1 12.99023474 11.47527551
10 13.64275223 11.94885618
100 13.96164969 12.19933171
EOD
$d1 << EOD
0.1 14.01881802 11.92715519
1 13.95272193 11.75295466
10 12.07920559 10.05435143
100 13.46533508 11.44949295
EOD
$d2 << EOD
0.1 13.99504831
100 13.99504831
EOD
$d3 << EOD
0.1 13.47050509
100 13.47050509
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
