set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "/tmp/repro-docs3/figures/fig11_points_cancer.png"
set title "Cancer (w_train 0.75, uniform:0.5:1): J(avg) vs |W|, λ = 1"
set xlabel "points in W"
set ylabel "J(avg) over P(w), mean ± std over seeds"
set grid
set key outside right top box
set xtics ("2" 0, "4" 1, "6" 2, "11" 3) rotate by -20
set xrange [-0.5:3.5]
$d0 << EOD
0 16.20922251 11.42820287
1 14.66536555 11.88537565
2 13.45660329 11.44383861
3 13.07265234 11.4343937
EOD
$d1 << EOD
0 18.49036419 12.27760575
1 14.31146082 11.70181625
2 14.00041528 11.79538944
3 13.60681826 11.78429368
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "df", $d1 using 1:2:3 with yerrorlines lw 2 title "rdf"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "/tmp/repro-docs3/figures/fig11_points_cancer.svg"
set title "Cancer (w_train 0.75, uniform:0.5:1): J(avg) vs |W|, λ = 1"
set xlabel "points in W"
set ylabel "J(avg) over P(w), mean ± std over seeds"
set grid
set key outside right top box
set xtics ("2" 0, "4" 1, "6" 2, "11" 3) rotate by -20
set xrange [-0.5:3.5]
$d0 << EOD
0 16.20922251 11.42820287
1 14.66536555 11.88537565
2 13.45660329 11.44383861
3 13.07265234 11.4343937
EOD
$d1 << EOD
0 18.49036419 12.27760575
1 14.31146082 11.70181625
2 14.00041528 11.79538944
3 13.60681826 11.78429368
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "df", $d1 using 1:2:3 with yerrorlines lw 2 title "rdf"
