set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_mountain_car_coarse.png"
reset
set title "Mountain car, w_train = 0.95, 7 × 7 tabular, 1215 logits (model_nodes=7): deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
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
0.75 -76.4984 0.06826341138
0.775 -78.71637 0.0688474373
0.8 -80.92432 0.0686697941
0.825 -83.143345 0.07095710107
0.85 -85.36228 0.07275913658
0.875 -87.58115 0.07511030037
0.9 -89.7908 0.07698474885
0.925 -92.0111 0.07890160786
0.95 -94.2314 0.08081870383
0.975 -96.45171 0.08273479948
1 -98.672 0.08465354229
EOD
$d1 << EOD
0.75 -111.05575 5.228142715
0.775 -114.43793 5.432474927
0.8 -117.319 5.540945439
0.825 -120.309965 5.803869498
0.85 -123.83756 6.116644992
0.875 -126.8353 6.30230419
0.9 -130.02856 6.501017333
0.925 -133.564895 6.621168129
0.95 -136.42945 6.751812747
0.975 -139.31686 6.910011193
1 -142.614 6.941844808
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
0.75 -76.507 0.05465223387
0.775 -78.733575 0.06738724337
0.8 -80.95544 0.06941618639
0.825 -83.175575 0.07152844238
0.85 -85.39738 0.07357688163
0.875 -87.613925 0.07600963069
0.9 -89.83374 0.0781266496
0.925 -92.0404 0.08227367373
0.95 -94.2616 0.08435999183
0.975 -96.478895 0.08689528035
1 -98.698 0.08956437784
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
set output "docs/figures/fig4_returns_vs_w_mountain_car_coarse.svg"
reset
set title "Mountain car, w_train = 0.95, 7 × 7 tabular, 1215 logits (model_nodes=7): deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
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
0.75 -76.4984 0.06826341138
0.775 -78.71637 0.0688474373
0.8 -80.92432 0.0686697941
0.825 -83.143345 0.07095710107
0.85 -85.36228 0.07275913658
0.875 -87.58115 0.07511030037
0.9 -89.7908 0.07698474885
0.925 -92.0111 0.07890160786
0.95 -94.2314 0.08081870383
0.975 -96.45171 0.08273479948
1 -98.672 0.08465354229
EOD
$d1 << EOD
0.75 -111.05575 5.228142715
0.775 -114.43793 5.432474927
0.8 -117.319 5.540945439
0.825 -120.309965 5.803869498
0.85 -123.83756 6.116644992
0.875 -126.8353 6.30230419
0.9 -130.02856 6.501017333
0.925 -133.564895 6.621168129
0.95 -136.42945 6.751812747
0.975 -139.31686 6.910011193
1 -142.614 6.941844808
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
0.75 -76.507 0.05465223387
0.775 -78.733575 0.06738724337
0.8 -80.95544 0.06941618639
0.825 -83.175575 0.07152844238
0.85 -85.39738 0.07357688163
0.875 -87.613925 0.07600963069
0.9 -89.83374 0.0781266496
0.925 -92.0404 0.08227367373
0.95 -94.2616 0.08435999183
0.975 -96.478895 0.08689528035
1 -98.698 0.08956437784
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1 (identical to df)"
