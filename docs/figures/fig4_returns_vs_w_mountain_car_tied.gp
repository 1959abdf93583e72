set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_mountain_car_tied.png"
reset
set title "Mountain car, w_train = 0.95, 15 × 15, 9 tied logits (model=tied): deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.1
set object 1 rect from 0.75, graph 0 to 1, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0.75:1" at 0.75, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.95, graph 0 to 0.95, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.95, graph 0.89 right offset -0.5,0 tc rgb '#222222' front
$d0 << EOD
0.75 -150 0
0.775 -155 0
0.8 -160 0
0.825 -165 9.473903143e-15
0.85 -170 9.473903143e-15
0.875 -175 0
0.9 -180 0
0.925 -185 0
0.95 -190 9.473903143e-15
0.975 -195 9.473903143e-15
1 -200 0
EOD
$d1 << EOD
0.75 -150 0
0.775 -155 0
0.8 -160 0
0.825 -165 9.473903143e-15
0.85 -170 9.473903143e-15
0.875 -175 0
0.9 -180 0
0.925 -185 0
0.95 -190 9.473903143e-15
0.975 -195 9.473903143e-15
1 -200 0
EOD
$d2 << EOD
0.75 -77.01255 0.01388713433
0.775 -79.25359 0.01636711608
0.8 -81.51572 0.01517144101
0.825 -83.758905 0.01654647067
0.85 -85.99962 0.01802027747
0.875 -88.229075 0.006648522183
0.9 -90.4108 0.007686640648
0.925 -92.58636 0.005538139479
0.95 -94.79239 0.005712334607
0.975 -96.94589 0.008232482412
1 -99.054 0.007333333333
EOD
$d3 << EOD
0.75 -150 0
0.775 -155 0
0.8 -160 0
0.825 -165 9.473903143e-15
0.85 -170 9.473903143e-15
0.875 -175 0
0.9 -180 0
0.925 -185 0
0.95 -190 9.473903143e-15
0.975 -195 9.473903143e-15
1 -200 0
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle (identical to df)", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1 (identical to df)"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_mountain_car_tied.svg"
reset
set title "Mountain car, w_train = 0.95, 15 × 15, 9 tied logits (model=tied): deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.1
set object 1 rect from 0.75, graph 0 to 1, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0.75:1" at 0.75, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.95, graph 0 to 0.95, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.95, graph 0.89 right offset -0.5,0 tc rgb '#222222' front
$d0 << EOD
0.75 -150 0
0.775 -155 0
0.8 -160 0
0.825 -165 9.473903143e-15
0.85 -170 9.473903143e-15
0.875 -175 0
0.9 -180 0
0.925 -185 0
0.95 -190 9.473903143e-15
0.975 -195 9.473903143e-15
1 -200 0
EOD
$d1 << EOD
0.75 -150 0
0.775 -155 0
0.8 -160 0
0.825 -165 9.473903143e-15
0.85 -170 9.473903143e-15
0.875 -175 0
0.9 -180 0
0.925 -185 0
0.95 -190 9.473903143e-15
0.975 -195 9.473903143e-15
1 -200 0
EOD
$d2 << EOD
0.75 -77.01255 0.01388713433
0.775 -79.25359 0.01636711608
0.8 -81.51572 0.01517144101
0.825 -83.758905 0.01654647067
0.85 -85.99962 0.01802027747
0.875 -88.229075 0.006648522183
0.9 -90.4108 0.007686640648
0.925 -92.58636 0.005538139479
0.95 -94.79239 0.005712334607
0.975 -96.94589 0.008232482412
1 -99.054 0.007333333333
EOD
$d3 << EOD
0.75 -150 0
0.775 -155 0
0.8 -160 0
0.825 -165 9.473903143e-15
0.85 -170 9.473903143e-15
0.875 -175 0
0.9 -180 0
0.925 -185 0
0.95 -190 9.473903143e-15
0.975 -195 9.473903143e-15
1 -200 0
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle (identical to df)", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1 (identical to df)"
