set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_mountain_car.png"
set title "Mountain car, w_train = 0.95: deployed return vs test preference (mean over 10 seeds)"
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside right top box
$d0 << EOD
0.75 -76.26035
0.775 -78.47292
0.8 -80.6872
0.825 -82.9013
0.85 -85.11367
0.875 -87.327725
0.9 -89.53998
0.925 -91.75585
0.95 -93.9699
0.975 -96.18199
1 -98.408
EOD
$d1 << EOD
0.75 -112.298
0.775 -115.069175
0.8 -117.82904
0.825 -120.877015
0.85 -123.29978
0.875 -125.92065
0.9 -128.71144
0.925 -131.49671
0.95 -133.41681
0.975 -136.348545
1 -139.198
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
0.75 -76.2577
0.775 -78.472375
0.8 -80.68704
0.825 -82.899975
0.85 -85.11458
0.875 -87.330925
0.9 -89.54556
0.925 -91.762035
0.95 -93.97669
0.975 -96.19135
1 -98.406
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf λ=1"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_mountain_car.svg"
set title "Mountain car, w_train = 0.95: deployed return vs test preference (mean over 10 seeds)"
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside right top box
$d0 << EOD
0.75 -76.26035
0.775 -78.47292
0.8 -80.6872
0.825 -82.9013
0.85 -85.11367
0.875 -87.327725
0.9 -89.53998
0.925 -91.75585
0.95 -93.9699
0.975 -96.18199
1 -98.408
EOD
$d1 << EOD
0.75 -112.298
0.775 -115.069175
0.8 -117.82904
0.825 -120.877015
0.85 -123.29978
0.875 -125.92065
0.9 -128.71144
0.925 -131.49671
0.95 -133.41681
0.975 -136.348545
1 -139.198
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
0.75 -76.2577
0.775 -78.472375
0.8 -80.68704
0.825 -82.899975
0.85 -85.11458
0.875 -87.330925
0.9 -89.54556
0.925 -91.762035
0.95 -93.97669
0.975 -96.19135
1 -98.406
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf λ=1"
