set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer_0.25.png"
reset
set title "Cancer, w_train = 0.25: deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.1
set object 1 rect from 0, graph 0 to 0.5, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0:0.5" at 0, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.25, graph 0 to 0.25, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.25, graph 0.89 left offset 0.5,0 tc rgb '#222222' front
$d0 << EOD
0 0 0
0.1 -1.907915124 0.4075459493
0.2 -3.767533567 0.7959179531
0.3 -3.753208147 0.915830728
0.4 -3.177665662 1.059836699
0.5 -2.395739926 1.525484472
EOD
$d1 << EOD
0 0 0
0.1 -1.907915124 0.4075459493
0.2 -3.815830249 0.8150918987
0.3 -5.628079124 1.239488225
0.4 -6.111258842 1.95270394
0.5 -5.336491563 2.958562963
EOD
$d2 << EOD
0 0 0
0.1 -1.907915124 0.4075459493
0.2 -3.199829476 0.7220241664
0.3 -2.65033456 1.085142687
0.4 -0.2955427935 1.68828158
0.5 3.257420653 2.249700788
EOD
$d3 << EOD
0 0 0
0.1 -1.907915124 0.4075459493
0.2 -3.787003177 0.8009534902
0.3 -3.832963363 0.9263571176
0.4 -1.335780305 1.451239566
0.5 1.1812325 1.718048424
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
set output "docs/figures/fig4_returns_vs_w_cancer_0.25.svg"
reset
set title "Cancer, w_train = 0.25: deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.1
set object 1 rect from 0, graph 0 to 0.5, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0:0.5" at 0, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.25, graph 0 to 0.25, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.25, graph 0.89 left offset 0.5,0 tc rgb '#222222' front
$d0 << EOD
0 0 0
0.1 -1.907915124 0.4075459493
0.2 -3.767533567 0.7959179531
0.3 -3.753208147 0.915830728
0.4 -3.177665662 1.059836699
0.5 -2.395739926 1.525484472
EOD
$d1 << EOD
0 0 0
0.1 -1.907915124 0.4075459493
0.2 -3.815830249 0.8150918987
0.3 -5.628079124 1.239488225
0.4 -6.111258842 1.95270394
0.5 -5.336491563 2.958562963
EOD
$d2 << EOD
0 0 0
0.1 -1.907915124 0.4075459493
0.2 -3.199829476 0.7220241664
0.3 -2.65033456 1.085142687
0.4 -0.2955427935 1.68828158
0.5 3.257420653 2.249700788
EOD
$d3 << EOD
0 0 0
0.1 -1.907915124 0.4075459493
0.2 -3.787003177 0.8009534902
0.3 -3.832963363 0.9263571176
0.4 -1.335780305 1.451239566
0.5 1.1812325 1.718048424
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#000000' fs transparent solid 0.18 noborder notitle, \
     $d3 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#000000' dt 4 pt 9 ps 0.9 lw 2 title "true", \
     $d3 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1"
