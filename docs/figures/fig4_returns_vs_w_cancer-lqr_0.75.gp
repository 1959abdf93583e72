set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer-lqr_0.75.png"
reset
set title "Cancer planned by soft LQR (cancer-lqr), w_train = 0.75: deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set object 1 rect from 0.5, graph 0 to 1, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0.5:1" at 0.5, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.75, graph 0 to 0.75, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.75, graph 0.89 left offset 0.5,0 tc rgb '#222222' front
$d0 << EOD
0.5 -6.399029801 1.82869345
0.6 -2.915845546 2.079932138
0.7 0.9987464439 2.448300836
0.8 4.391549538 2.88437118
0.9 7.023661697 3.340716818
1 9.040359672 3.811117444
EOD
$d1 << EOD
0.5 -12.03332933 2.15923692
0.6 -12.83438183 2.561353914
0.7 -13.93707378 2.953753175
0.8 -15.13129215 3.432229887
0.9 -15.57632324 4.312323866
1 -11.92472713 4.767203468
EOD
$d2 << EOD
0.5 -6.732996512 1.866154527
0.6 -3.285531368 2.112501293
0.7 0.7798003169 2.462733339
0.8 4.43442539 2.880844274
0.9 7.364352874 3.318693794
1 9.676775491 3.769514613
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_cancer-lqr_0.75.svg"
reset
set title "Cancer planned by soft LQR (cancer-lqr), w_train = 0.75: deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set object 1 rect from 0.5, graph 0 to 1, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0.5:1" at 0.5, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.75, graph 0 to 0.75, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.75, graph 0.89 left offset 0.5,0 tc rgb '#222222' front
$d0 << EOD
0.5 -6.399029801 1.82869345
0.6 -2.915845546 2.079932138
0.7 0.9987464439 2.448300836
0.8 4.391549538 2.88437118
0.9 7.023661697 3.340716818
1 9.040359672 3.811117444
EOD
$d1 << EOD
0.5 -12.03332933 2.15923692
0.6 -12.83438183 2.561353914
0.7 -13.93707378 2.953753175
0.8 -15.13129215 3.432229887
0.9 -15.57632324 4.312323866
1 -11.92472713 4.767203468
EOD
$d2 << EOD
0.5 -6.732996512 1.866154527
0.6 -3.285531368 2.112501293
0.7 0.7798003169 2.462733339
0.8 4.43442539 2.880844274
0.9 7.364352874 3.318693794
1 9.676775491 3.769514613
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1"
