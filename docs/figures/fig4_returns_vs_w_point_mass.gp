set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_point_mass.png"
reset
set title "Point mass, w_train = 0.75 (towards target A): deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set object 1 rect from 0, graph 0 to 1, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0:1" at 0, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.75, graph 0 to 0.75, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.75, graph 0.89 right offset -0.5,0 tc rgb '#222222' front
$d0 << EOD
0 -1.271320557 0.00327988052
0.1 -9.021404811 0.002759478679
0.2 -15.33206201 0.002527813793
0.3 -20.20493413 0.002760293612
0.4 -23.64882076 0.003408968345
0.5 -25.67872806 0.004323625681
0.6 -26.31293573 0.005405027527
0.7 -25.57088202 0.006603064446
0.8 -23.4721077 0.007891593301
0.9 -20.03580373 0.009255140266
1 -15.2806408 0.01068352925
EOD
$d1 << EOD
0 -1.2691504 0.003288582596
0.1 -9.018004083 0.002750519078
0.2 -15.32640592 0.002588774989
0.3 -20.19894537 0.002884592484
0.4 -23.64637504 0.003551237003
0.5 -25.68386662 0.004462325664
0.6 -26.32902507 0.005539014491
0.7 -25.60046056 0.006739189617
0.8 -23.51698226 0.008038323299
0.9 -20.09719507 0.009420311715
1 -15.35931457 0.01087362083
EOD
$d2 << EOD
0 -1.271149666 0.003293443276
0.1 -9.021168032 0.002755361408
0.2 -15.33157851 0.002549828976
0.3 -20.20424644 0.002803698095
0.4 -23.6480856 0.003451137155
0.5 -25.67809994 0.004354640765
0.6 -26.31252856 0.005423970023
0.7 -25.57076793 0.006611907107
0.8 -23.47232464 0.007892767124
0.9 -20.03636299 0.009250745025
1 -15.28153253 0.01067515234
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1 (identical to df)"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig4_returns_vs_w_point_mass.svg"
reset
set title "Point mass, w_train = 0.75 (towards target A): deployed return vs test preference\nmean over 10 seeds, band: ± s.e."
set xlabel "test preference w (weight of r1)"
set ylabel "true return J(w)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 5.8
set object 1 rect from 0, graph 0 to 1, graph 1 behind fc rgb '#777777' fs transparent solid 0.12 noborder
set label 1 "training P(w) uniform:0:1" at 0, graph 0.95 left offset 0.5,0 tc rgb '#777777' front
set arrow 2 from 0.75, graph 0 to 0.75, graph 1 nohead dt 2 lw 1.5 lc rgb '#222222' front
set label 2 "w_train" at 0.75, graph 0.89 right offset -0.5,0 tc rgb '#222222' front
$d0 << EOD
0 -1.271320557 0.00327988052
0.1 -9.021404811 0.002759478679
0.2 -15.33206201 0.002527813793
0.3 -20.20493413 0.002760293612
0.4 -23.64882076 0.003408968345
0.5 -25.67872806 0.004323625681
0.6 -26.31293573 0.005405027527
0.7 -25.57088202 0.006603064446
0.8 -23.4721077 0.007891593301
0.9 -20.03580373 0.009255140266
1 -15.2806408 0.01068352925
EOD
$d1 << EOD
0 -1.2691504 0.003288582596
0.1 -9.018004083 0.002750519078
0.2 -15.32640592 0.002588774989
0.3 -20.19894537 0.002884592484
0.4 -23.64637504 0.003551237003
0.5 -25.68386662 0.004462325664
0.6 -26.32902507 0.005539014491
0.7 -25.60046056 0.006739189617
0.8 -23.51698226 0.008038323299
0.9 -20.09719507 0.009420311715
1 -15.35931457 0.01087362083
EOD
$d2 << EOD
0 -1.271149666 0.003293443276
0.1 -9.021168032 0.002755361408
0.2 -15.33157851 0.002549828976
0.3 -20.20424644 0.002803698095
0.4 -23.6480856 0.003451137155
0.5 -25.67809994 0.004354640765
0.6 -26.31252856 0.005423970023
0.7 -25.57076793 0.006611907107
0.8 -23.47232464 0.007892767124
0.9 -20.03636299 0.009250745025
1 -15.28153253 0.01067515234
EOD
plot $d0 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#D55E00' fs transparent solid 0.18 noborder notitle, \
     $d1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#0072B2' fs transparent solid 0.18 noborder notitle, \
     $d2 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#009E73' fs transparent solid 0.18 noborder notitle, \
     $d0 using 1:2 with linespoints lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $d1 using 1:2 with linespoints lc rgb '#0072B2' dt 2 pt 5 ps 0.8 lw 2 title "mle", \
     $d2 using 1:2 with linespoints lc rgb '#009E73' dt 5 pt 6 ps 1 lw 2 title "rdf λ=1 (identical to df)"
