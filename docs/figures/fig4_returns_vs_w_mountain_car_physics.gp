set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_mountain_car_physics.png"
reset
set title "Mountain car, w_train = 0.95, linearised physics, 3 parameters (model=physics): deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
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
0.75 -88.49295 0.6400177491
0.775 -90.721625 0.6332439055
0.8 -92.9946 0.6129233333
0.825 -95.61734 0.6391437162
0.85 -98.24609 0.7658726724
0.875 -100.879325 0.6922134365
0.9 -103.7359 0.7448923103
0.925 -106.010135 0.8373690805
0.95 -108.51277 0.8107168356
0.975 -111.419355 0.7507795868
1 -113.64 0.8091806556
EOD
$d1 << EOD
0.75 -104.41825 0.6936602645
0.775 -108.66845 0.6325504367
0.8 -113.3168 0.7352045242
0.825 -117.32915 0.6584686116
0.85 -121.3274 0.6858686191
0.875 -125.6361 0.7115113904
0.9 -129.02536 0.7593963022
0.925 -132.359495 0.775954375
0.95 -135.79064 0.7721959638
0.975 -139.178385 0.7959437459
1 -142.564 0.742061992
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
0.75 -87.46365 0.4753222769
0.775 -90.032475 0.4597539152
0.8 -92.61844 0.6487342958
0.825 -95.415945 0.640770531
0.85 -98.13937 0.6562331843
0.875 -100.520925 0.6570787381
0.9 -103.14996 0.6489741901
0.925 -105.786425 0.6636958079
0.95 -108.63506 0.7131738387
0.975 -110.76834 0.5678514644
1 -113.552 0.5240203558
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
set output "docs/figures/fig4_returns_vs_w_mountain_car_physics.svg"
reset
set title "Mountain car, w_train = 0.95, linearised physics, 3 parameters (model=physics): deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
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
0.75 -88.49295 0.6400177491
0.775 -90.721625 0.6332439055
0.8 -92.9946 0.6129233333
0.825 -95.61734 0.6391437162
0.85 -98.24609 0.7658726724
0.875 -100.879325 0.6922134365
0.9 -103.7359 0.7448923103
0.925 -106.010135 0.8373690805
0.95 -108.51277 0.8107168356
0.975 -111.419355 0.7507795868
1 -113.64 0.8091806556
EOD
$d1 << EOD
0.75 -104.41825 0.6936602645
0.775 -108.66845 0.6325504367
0.8 -113.3168 0.7352045242
0.825 -117.32915 0.6584686116
0.85 -121.3274 0.6858686191
0.875 -125.6361 0.7115113904
0.9 -129.02536 0.7593963022
0.925 -132.359495 0.775954375
0.95 -135.79064 0.7721959638
0.975 -139.178385 0.7959437459
1 -142.564 0.742061992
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
0.75 -87.46365 0.4753222769
0.775 -90.032475 0.4597539152
0.8 -92.61844 0.6487342958
0.825 -95.415945 0.640770531
0.85 -98.13937 0.6562331843
0.875 -100.520925 0.6570787381
0.9 -103.14996 0.6489741901
0.925 -105.786425 0.6636958079
0.95 -108.63506 0.7131738387
0.975 -110.76834 0.5678514644
1 -113.552 0.5240203558
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1"
