set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer_0.25.png"
set title "Cancer, w_train = 0.25: deployed return vs test preference (mean over 10 seeds)"
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside right top box
$d0 << EOD
0 0
0.1 -1.907915124
0.2 -3.767533567
0.3 -3.753208147
0.4 -3.177665662
0.5 -2.395739926
EOD
$d1 << EOD
0 0
0.1 -1.907915124
0.2 -3.815830249
0.3 -5.628079124
0.4 -6.111258842
0.5 -5.336491563
EOD
$d2 << EOD
0 0
0.1 -1.907915124
0.2 -3.199829476
0.3 -2.65033456
0.4 -0.2955427935
0.5 3.257420653
EOD
$d3 << EOD
0 0
0.1 -1.907915124
0.2 -3.787003177
0.3 -3.832963363
0.4 -1.335780305
0.5 1.1812325
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf λ=1"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer_0.25.svg"
set title "Cancer, w_train = 0.25: deployed return vs test preference (mean over 10 seeds)"
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside right top box
$d0 << EOD
0 0
0.1 -1.907915124
0.2 -3.767533567
0.3 -3.753208147
0.4 -3.177665662
0.5 -2.395739926
EOD
$d1 << EOD
0 0
0.1 -1.907915124
0.2 -3.815830249
0.3 -5.628079124
0.4 -6.111258842
0.5 -5.336491563
EOD
$d2 << EOD
0 0
0.1 -1.907915124
0.2 -3.199829476
0.3 -2.65033456
0.4 -0.2955427935
0.5 3.257420653
EOD
$d3 << EOD
0 0
0.1 -1.907915124
0.2 -3.787003177
0.3 -3.832963363
0.4 -1.335780305
0.5 1.1812325
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf λ=1"
