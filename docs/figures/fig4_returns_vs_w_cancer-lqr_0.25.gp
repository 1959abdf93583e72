set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer-lqr_0.25.png"
reset
set title "Cancer planned by soft LQR (cancer-lqr), w_train = 0.25: deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set object 1 rect from 0, graph 0 to 0.5, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0:0.5" at 0, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.25, graph 0 to 0.25, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.25, graph 0.89 left offset 0.5,0 tc rgb '#222222' front
$d0 << EOD
0 -12.55265873 0
0.1 -7.478948053 0.3781847637
0.2 -5.725698485 0.8020112732
0.3 -5.748071185 1.098974776
0.4 -6.564843995 1.445516317
0.5 -9.941449306 2.104248036
EOD
$d1 << EOD
0 -12.55265873 0
0.1 -11.84551394 0.4519243417
0.2 -11.4400086 0.8937366464
0.3 -11.33614272 1.325508799
0.4 -11.5339163 1.747315997
0.5 -12.03332933 2.15923692
EOD
$d2 << EOD
0 -12.55265873 0
0.1 -8.116175871 0.4136682086
0.2 -6.21486074 0.8341414891
0.3 -5.909447555 1.140707604
0.4 -5.113782203 1.325374696
0.5 -5.282806122 1.715385608
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer-lqr_0.25.svg"
reset
set title "Cancer planned by soft LQR (cancer-lqr), w_train = 0.25: deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set object 1 rect from 0, graph 0 to 0.5, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0:0.5" at 0, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.25, graph 0 to 0.25, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.25, graph 0.89 left offset 0.5,0 tc rgb '#222222' front
$d0 << EOD
0 -12.55265873 0
0.1 -7.478948053 0.3781847637
0.2 -5.725698485 0.8020112732
0.3 -5.748071185 1.098974776
0.4 -6.564843995 1.445516317
0.5 -9.941449306 2.104248036
EOD
$d1 << EOD
0 -12.55265873 0
0.1 -11.84551394 0.4519243417
0.2 -11.4400086 0.8937366464
0.3 -11.33614272 1.325508799
0.4 -11.5339163 1.747315997
0.5 -12.03332933 2.15923692
EOD
$d2 << EOD
0 -12.55265873 0
0.1 -8.116175871 0.4136682086
0.2 -6.21486074 0.8341414891
0.3 -5.909447555 1.140707604
0.4 -5.113782203 1.325374696
0.5 -5.282806122 1.715385608
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1"
