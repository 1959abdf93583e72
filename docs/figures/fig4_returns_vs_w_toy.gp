set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_toy.png"
reset
set title "Toy, w_train = 1 (RDF trained on [0.5, 1], λ from {0, 1, 10}): deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.1
set object 1 rect from 0.5, graph 0 to 1, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0.5:1" at 0.5, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set object 2 rect from 0.75, graph 0 to 1, graph 1 behind fc rgb '#0072B2' fs transparent solid 0.12 noborder
set label 2 "--eval-pw uniform:0.75:1" at 0.75, graph 0.89 left offset 0.5,0 tc rgb '#0072B2' front
set arrow 3 from 1, graph 0 to 1, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 3 "w_train" at 1, graph 0.83 right offset -0.5,0 tc rgb '#222222' front
$d0 << EOD
0.5 -116.035503 0
0.55 -101.9319527 0
0.6 -87.82840237 0
0.65 -73.72485207 0
0.7 -59.62130178 0
0.75 -45.51775148 0
0.8 -31.41420118 2.368475786e-15
0.85 -17.31065089 1.184237893e-15
0.9 -3.207100592 0
0.95 10.8964497 0
1 58 0
EOD
$d1 << EOD
0.5 853.2668639 110.5663464
0.55 771.8801775 99.66557083
0.6 690.4934911 88.76481164
0.65 609.1068047 77.8640757
0.7 527.7201183 66.96337436
0.75 446.333432 56.06272781
0.8 364.9467456 45.16217571
0.85 283.5600592 34.26180822
0.9 202.1733728 23.36188376
0.95 115.2246746 12.57569113
1 54 0
EOD
$d2 << EOD
0.5 1031.710059 7.579122515e-14
0.55 932.6390533 0
0.6 833.5680473 7.579122515e-14
0.65 734.4970414 0
0.7 635.4260355 3.789561257e-14
0.75 536.3550296 3.789561257e-14
0.8 437.2840237 0
0.85 338.2130178 1.894780629e-14
0.9 239.1420118 0
0.95 140.0710059 9.473903143e-15
1 58 0
EOD
$d3 << EOD
0.5 916.935503 114.7745562
0.55 829.1819527 103.4571006
0.6 741.4284024 92.13964497
0.65 653.6748521 80.82218935
0.7 565.9213018 69.50473373
0.75 478.1677515 58.18727811
0.8 390.4142012 46.86982249
0.85 302.6606509 35.55236686
0.9 214.9071006 24.23491124
0.95 127.1535503 12.91745562
1 54.4 0.4
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#00664A' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#00664A' dt 3 pt 4 ps 1 lw 2 title "rdf λ=0"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_toy.svg"
reset
set title "Toy, w_train = 1 (RDF trained on [0.5, 1], λ from {0, 1, 10}): deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.1
set object 1 rect from 0.5, graph 0 to 1, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0.5:1" at 0.5, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set object 2 rect from 0.75, graph 0 to 1, graph 1 behind fc rgb '#0072B2' fs transparent solid 0.12 noborder
set label 2 "--eval-pw uniform:0.75:1" at 0.75, graph 0.89 left offset 0.5,0 tc rgb '#0072B2' front
set arrow 3 from 1, graph 0 to 1, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 3 "w_train" at 1, graph 0.83 right offset -0.5,0 tc rgb '#222222' front
$d0 << EOD
0.5 -116.035503 0
0.55 -101.9319527 0
0.6 -87.82840237 0
0.65 -73.72485207 0
0.7 -59.62130178 0
0.75 -45.51775148 0
0.8 -31.41420118 2.368475786e-15
0.85 -17.31065089 1.184237893e-15
0.9 -3.207100592 0
0.95 10.8964497 0
1 58 0
EOD
$d1 << EOD
0.5 853.2668639 110.5663464
0.55 771.8801775 99.66557083
0.6 690.4934911 88.76481164
0.65 609.1068047 77.8640757
0.7 527.7201183 66.96337436
0.75 446.333432 56.06272781
0.8 364.9467456 45.16217571
0.85 283.5600592 34.26180822
0.9 202.1733728 23.36188376
0.95 115.2246746 12.57569113
1 54 0
EOD
$d2 << EOD
0.5 1031.710059 7.579122515e-14
0.55 932.6390533 0
0.6 833.5680473 7.579122515e-14
0.65 734.4970414 0
0.7 635.4260355 3.789561257e-14
0.75 536.3550296 3.789561257e-14
0.8 437.2840237 0
0.85 338.2130178 1.894780629e-14
0.9 239.1420118 0
0.95 140.0710059 9.473903143e-15
1 58 0
EOD
$d3 << EOD
0.5 916.935503 114.7745562
0.55 829.1819527 103.4571006
0.6 741.4284024 92.13964497
0.65 653.6748521 80.82218935
0.7 565.9213018 69.50473373
0.75 478.1677515 58.18727811
0.8 390.4142012 46.86982249
0.85 302.6606509 35.55236686
0.9 214.9071006 24.23491124
0.95 127.1535503 12.91745562
1 54.4 0.4
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#00664A' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#00664A' dt 3 pt 4 ps 1 lw 2 title "rdf λ=0"
