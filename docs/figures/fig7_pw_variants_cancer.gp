set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "/tmp/repro-docs3/figures/fig7_pw_variants_cancer.png"
set title "Cancer (w_train 0.75): RDF and DF for several P(w), λ = 1"
set xlabel "P(w)"
set ylabel "J(avg) over P(w), mean ± std over seeds"
set grid
set key outside right top box
set xtics ("uniform:0.5:1" 0, "uniform:0.75:1" 1, "uniform:0.5:0.75" 2, "beta:2:2:0.5:1" 3, "uniform:0.5:1;exclude=train" 4) rotate by -20
set xrange [-0.5:4.5]
$d0 << EOD
0 13.45660329 11.44383861
1 21.40407359 15.27188794
2 4.741231093 8.434929007
3 12.96415397 11.54356355
4 13.45660329 11.44383861
EOD
$d1 << EOD
0 14.00041528 11.79538944
1 22.37105453 14.0962934
2 7.503832179 9.37303303
3 13.72733475 12.13003614
4 14.00041528 11.79538944
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "df", $d1 using 1:2:3 with yerrorlines lw 2 title "rdf"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "/tmp/repro-docs3/figures/fig7_pw_variants_cancer.svg"
set title "Cancer (w_train 0.75): RDF and DF for several P(w), λ = 1"
set xlabel "P(w)"
set ylabel "J(avg) over P(w), mean ± std over seeds"
set grid
set key outside right top box
set xtics ("uniform:0.5:1" 0, "uniform:0.75:1" 1, "uniform:0.5:0.75" 2, "beta:2:2:0.5:1" 3, "uniform:0.5:1;exclude=train" 4) rotate by -20
set xrange [-0.5:4.5]
$d0 << EOD
0 13.45660329 11.44383861
1 21.40407359 15.27188794
2 4.741231093 8.434929007
3 12.96415397 11.54356355
4 13.45660329 11.44383861
EOD
$d1 << EOD
0 14.00041528 11.79538944
1 22.37105453 14.0962934
2 7.503832179 9.37303303
3 13.72733475 12.13003614
4 14.00041528 11.79538944
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "df", $d1 using 1:2:3 with yerrorlines lw 2 title "rdf"
