set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer_0.75.png"
set title "Cancer, w_train = 0.75: deployed return vs test preference (mean over 10 seeds)"
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside right top box
$d0 << EOD
0.5 -7.357755119
0.6 -0.5704226401
0.7 10.0269641
0.8 16.61814695
0.9 22.50802775
1 33.1147124
EOD
$d1 << EOD
0.5 -5.336491563
0.6 -0.6334990133
0.7 4.155646024
0.8 11.14805158
0.9 21.51692949
1 33.15054215
EOD
$d2 << EOD
0.5 3.257420653
0.6 7.308220292
0.7 12.20660833
0.8 18.16257718
0.9 24.92055557
1 33.15032988
EOD
$d3 << EOD
0.5 -3.366636063
0.6 5.85372175
0.7 11.25500912
0.8 16.01244445
0.9 22.48274403
1 32.87908483
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf λ=1"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer_0.75.svg"
set title "Cancer, w_train = 0.75: deployed return vs test preference (mean over 10 seeds)"
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside right top box
$d0 << EOD
0.5 -7.357755119
0.6 -0.5704226401
0.7 10.0269641
0.8 16.61814695
0.9 22.50802775
1 33.1147124
EOD
$d1 << EOD
0.5 -5.336491563
0.6 -0.6334990133
0.7 4.155646024
0.8 11.14805158
0.9 21.51692949
1 33.15054215
EOD
$d2 << EOD
0.5 3.257420653
0.6 7.308220292
0.7 12.20660833
0.8 18.16257718
0.9 24.92055557
1 33.15032988
EOD
$d3 << EOD
0.5 -3.366636063
0.6 5.85372175
0.7 11.25500912
0.8 16.01244445
0.9 22.48274403
1 32.87908483
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf λ=1"
