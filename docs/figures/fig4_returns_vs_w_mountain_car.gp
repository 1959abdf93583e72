set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "/tmp/repro-docs3/figures/fig4_returns_vs_w_mountain_car.png"
set title "Mountain car, w_train = 0.95: deployed return vs test preference (mean over 10 seeds)"
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside right top box
$d0 << EOD
0.75 -76.4026
0.775 -78.62074
0.8 -80.84216
0.825 -83.06039
0.85 -85.28035
0.875 -87.5004
0.9 -89.71872
0.925 -91.93704
0.95 -94.15536
0.975 -96.375635
1 -98.596
EOD
$d1 << EOD
0.75 -112.18105
0.775 -115.07131
0.8 -117.92372
0.825 -120.6772
0.85 -123.31013
0.875 -125.800125
0.9 -128.61902
0.925 -131.3439
0.95 -133.54778
0.975 -136.39545
1 -139.21
EOD
$d2 << EOD
0.75 -77.01255
0.775 -79.25359
0.8 -81.51572
0.825 -83.758905
0.85 -85.99962
0.875 -88.229075
0.9 -90.4108
0.925 -92.58636
0.95 -94.79239
0.975 -96.94589
1 -99.054
EOD
$d3 << EOD
0.75 -76.3964
0.775 -78.61436
0.8 -80.83232
0.825 -83.05028
0.85 -85.26824
0.875 -87.4862
0.9 -89.70416
0.925 -91.923985
0.95 -94.14199
0.975 -96.36195
1 -98.58
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf λ=1"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "/tmp/repro-docs3/figures/fig4_returns_vs_w_mountain_car.svg"
set title "Mountain car, w_train = 0.95: deployed return vs test preference (mean over 10 seeds)"
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside right top box
$d0 << EOD
0.75 -76.4026
0.775 -78.62074
0.8 -80.84216
0.825 -83.06039
0.85 -85.28035
0.875 -87.5004
0.9 -89.71872
0.925 -91.93704
0.95 -94.15536
0.975 -96.375635
1 -98.596
EOD
$d1 << EOD
0.75 -112.18105
0.775 -115.07131
0.8 -117.92372
0.825 -120.6772
0.85 -123.31013
0.875 -125.800125
0.9 -128.61902
0.925 -131.3439
0.95 -133.54778
0.975 -136.39545
1 -139.21
EOD
$d2 << EOD
0.75 -77.01255
0.775 -79.25359
0.8 -81.51572
0.825 -83.758905
0.85 -85.99962
0.875 -88.229075
0.9 -90.4108
0.925 -92.58636
0.95 -94.79239
0.975 -96.94589
1 -99.054
EOD
$d3 << EOD
0.75 -76.3964
0.775 -78.61436
0.8 -80.83232
0.825 -83.05028
0.85 -85.26824
0.875 -87.4862
0.9 -89.70416
0.925 -91.923985
0.95 -94.14199
0.975 -96.36195
1 -98.58
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf λ=1"
