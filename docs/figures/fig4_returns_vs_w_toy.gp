set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_toy.png"
set title "Toy, w_train = 1 (RDF trained on [0.5, 1], λ from {0, 1, 10}): deployed return vs test preference (mean over 10 seeds)"
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside right top box
$d0 << EOD
0.5 -116.035503
0.55 -101.9319527
0.6 -87.82840237
0.65 -73.72485207
0.7 -59.62130178
0.75 -45.51775148
0.8 -31.41420118
0.85 -17.31065089
0.9 -3.207100592
0.95 10.8964497
1 58
EOD
$d1 << EOD
0.5 853.2668639
0.55 771.8801775
0.6 690.4934911
0.65 609.1068047
0.7 527.7201183
0.75 446.333432
0.8 364.9467456
0.85 283.5600592
0.9 202.1733728
0.95 115.2246746
1 54
EOD
$d2 << EOD
0.5 1031.710059
0.55 932.6390533
0.6 833.5680473
0.65 734.4970414
0.7 635.4260355
0.75 536.3550296
0.8 437.2840237
0.85 338.2130178
0.9 239.1420118
0.95 140.0710059
1 58
EOD
$d3 << EOD
0.5 916.935503
0.55 829.1819527
0.6 741.4284024
0.65 653.6748521
0.7 565.9213018
0.75 478.1677515
0.8 390.4142012
0.85 302.6606509
0.9 214.9071006
0.95 127.1535503
1 54.4
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf λ=0"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_toy.svg"
set title "Toy, w_train = 1 (RDF trained on [0.5, 1], λ from {0, 1, 10}): deployed return vs test preference (mean over 10 seeds)"
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside right top box
$d0 << EOD
0.5 -116.035503
0.55 -101.9319527
0.6 -87.82840237
0.65 -73.72485207
0.7 -59.62130178
0.75 -45.51775148
0.8 -31.41420118
0.85 -17.31065089
0.9 -3.207100592
0.95 10.8964497
1 58
EOD
$d1 << EOD
0.5 853.2668639
0.55 771.8801775
0.6 690.4934911
0.65 609.1068047
0.7 527.7201183
0.75 446.333432
0.8 364.9467456
0.85 283.5600592
0.9 202.1733728
0.95 115.2246746
1 54
EOD
$d2 << EOD
0.5 1031.710059
0.55 932.6390533
0.6 833.5680473
0.65 734.4970414
0.7 635.4260355
0.75 536.3550296
0.8 437.2840237
0.85 338.2130178
0.9 239.1420118
0.95 140.0710059
1 58
EOD
$d3 << EOD
0.5 916.935503
0.55 829.1819527
0.6 741.4284024
0.65 653.6748521
0.7 565.9213018
0.75 478.1677515
0.8 390.4142012
0.85 302.6606509
0.9 214.9071006
0.95 127.1535503
1 54.4
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf λ=0"
