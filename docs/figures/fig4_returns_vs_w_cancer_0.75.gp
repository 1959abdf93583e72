set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer_0.75.png"
reset
set title "Cancer, w_train = 0.75: deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.1
set object 1 rect from 0.5, graph 0 to 1, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0.5:1" at 0.5, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.75, graph 0 to 0.75, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.75, graph 0.89 left offset 0.5,0 tc rgb '#222222' front
$d0 << EOD
0.5 -7.357755119 2.215764254
0.6 -0.5704226401 1.828301031
0.7 10.0269641 3.143178263
0.8 16.61814695 4.062956461
0.9 22.50802775 4.78416305
1 33.1147124 5.320740868
EOD
$d1 << EOD
0.5 -5.336491563 2.958562963
0.6 -0.6334990133 3.833831807
0.7 4.155646024 3.883580949
0.8 11.14805158 3.885768135
0.9 21.51692949 4.711036064
1 33.15054215 5.327170064
EOD
$d2 << EOD
0.5 3.257420653 2.249700788
0.6 7.308220292 2.915541174
0.7 12.20660833 3.49503908
0.8 18.16257718 4.095768758
0.9 24.92055557 4.704657213
1 33.15032988 5.327237012
EOD
$d3 << EOD
0.5 -3.366636063 0.8645824279
0.6 5.85372175 2.711719309
0.7 11.25500912 3.295306675
0.8 16.01244445 3.701258772
0.9 22.48274403 4.647730363
1 32.87908483 5.443796371
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer_0.75.svg"
reset
set title "Cancer, w_train = 0.75: deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.1
set object 1 rect from 0.5, graph 0 to 1, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0.5:1" at 0.5, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.75, graph 0 to 0.75, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.75, graph 0.89 left offset 0.5,0 tc rgb '#222222' front
$d0 << EOD
0.5 -7.357755119 2.215764254
0.6 -0.5704226401 1.828301031
0.7 10.0269641 3.143178263
0.8 16.61814695 4.062956461
0.9 22.50802775 4.78416305
1 33.1147124 5.320740868
EOD
$d1 << EOD
0.5 -5.336491563 2.958562963
0.6 -0.6334990133 3.833831807
0.7 4.155646024 3.883580949
0.8 11.14805158 3.885768135
0.9 21.51692949 4.711036064
1 33.15054215 5.327170064
EOD
$d2 << EOD
0.5 3.257420653 2.249700788
0.6 7.308220292 2.915541174
0.7 12.20660833 3.49503908
0.8 18.16257718 4.095768758
0.9 24.92055557 4.704657213
1 33.15032988 5.327237012
EOD
$d3 << EOD
0.5 -3.366636063 0.8645824279
0.6 5.85372175 2.711719309
0.7 11.25500912 3.295306675
0.8 16.01244445 3.701258772
0.9 22.48274403 4.647730363
1 32.87908483 5.443796371
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1"
