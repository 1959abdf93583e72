set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig11_points_cancer.png"
set title "Cancer (w_train 0.75, uniform:0.5:1): J(avg) vs |W|, λ = 1"
set xlabel "points in W"
set ylabel "J(avg) over P(w), mean ± std over seeds"
set grid
set key outside right top box
set xtics ("2" 0, "4" 1, "6" 2, "11" 3) rotate by -20
set xrange [-0.5:3.5]
$d0 << EOD
0 16.20922251 11.42820287
1 14.66707965 11.88661704
2 13.47050509 11.45156413
3 13.09331601 11.44548386
EOD
$d1 << EOD
0 18.55660745 12.34783523
1 14.30096485 11.69416225
2 13.95272193 11.75295466
3 13.72629985 11.90281688
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "df", $d1 using 1:2:3 with yerrorlines lw 2 title "rdf"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig11_points_cancer.svg"
set title "Cancer (w_train 0.75, uniform:0.5:1): J(avg) vs |W|, λ = 1"
set xlabel "points in W"
set ylabel "J(avg) over P(w), mean ± std over seeds"
set grid
set key outside right top box
set xtics ("2" 0, "4" 1, "6" 2, "11" 3) rotate by -20
set xrange [-0.5:3.5]
$d0 << EOD
0 16.20922251 11.42820287
1 14.66707965 11.88661704
2 13.47050509 11.45156413
3 13.09331601 11.44548386
EOD
$d1 << EOD
0 18.55660745 12.34783523
1 14.30096485 11.69416225
2 13.95272193 11.75295466
3 13.72629985 11.90281688
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "df", $d1 using 1:2:3 with yerrorlines lw 2 title "rdf"
