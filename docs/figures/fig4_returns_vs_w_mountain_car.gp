set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_mountain_car.png"
reset
set title "Mountain car, w_train = 0.95: deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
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
0.75 -76.26035 0.05214728341
0.775 -78.47292 0.05398763089
0.8 -80.6872 0.05548506105
0.825 -82.9013 0.05699787813
0.85 -85.11367 0.05893088051
0.875 -87.327725 0.0604555329
0.9 -89.53998 0.06247167145
0.925 -91.75585 0.06500807642
0.95 -93.9699 0.06657009672
0.975 -96.18199 0.06871257195
1 -98.408 0.0710054771
EOD
$d1 << EOD
0.75 -112.298 2.969934718
0.775 -115.069175 2.917787854
0.8 -117.82904 2.896683653
0.825 -120.877015 2.913570518
0.85 -123.29978 2.839641736
0.875 -125.92065 2.775469072
0.9 -128.71144 2.648459018
0.925 -131.49671 2.737430577
0.95 -133.41681 2.561315092
0.975 -136.348545 2.613463287
1 -139.198 2.670884082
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
0.75 -76.2577 0.05309280135
0.775 -78.472375 0.05468324863
0.8 -80.68704 0.05627656153
0.825 -82.899975 0.05779138548
0.85 -85.11458 0.05938560394
0.875 -87.330925 0.06129634358
0.9 -89.54556 0.06290054796
0.925 -91.762035 0.06511953327
0.95 -93.97669 0.06674054149
0.975 -96.19135 0.06836327149
1 -98.406 0.06998730044
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1 (identical to df)"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_mountain_car.svg"
reset
set title "Mountain car, w_train = 0.95: deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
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
0.75 -76.26035 0.05214728341
0.775 -78.47292 0.05398763089
0.8 -80.6872 0.05548506105
0.825 -82.9013 0.05699787813
0.85 -85.11367 0.05893088051
0.875 -87.327725 0.0604555329
0.9 -89.53998 0.06247167145
0.925 -91.75585 0.06500807642
0.95 -93.9699 0.06657009672
0.975 -96.18199 0.06871257195
1 -98.408 0.0710054771
EOD
$d1 << EOD
0.75 -112.298 2.969934718
0.775 -115.069175 2.917787854
0.8 -117.82904 2.896683653
0.825 -120.877015 2.913570518
0.85 -123.29978 2.839641736
0.875 -125.92065 2.775469072
0.9 -128.71144 2.648459018
0.925 -131.49671 2.737430577
0.95 -133.41681 2.561315092
0.975 -136.348545 2.613463287
1 -139.198 2.670884082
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
0.75 -76.2577 0.05309280135
0.775 -78.472375 0.05468324863
0.8 -80.68704 0.05627656153
0.825 -82.899975 0.05779138548
0.85 -85.11458 0.05938560394
0.875 -87.330925 0.06129634358
0.9 -89.54556 0.06290054796
0.925 -91.762035 0.06511953327
0.95 -93.97669 0.06674054149
0.975 -96.19135 0.06836327149
1 -98.406 0.06998730044
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1 (identical to df)"
