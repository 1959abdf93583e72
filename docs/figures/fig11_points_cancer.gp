set terminal pngcairo size 960,1000 font 'Sans,11' noenhanced
set output "docs/figures/fig11_points_cancer.png"
set multiplot layout 2,1 title "Cancer (w_train 0.75, uniform:0.5:1): J(avg) vs |W|, λ = 1\n3 seeds; a seed is the same patient for DF and RDF"
reset
set title "J(avg) over P(w): mean ± s.e. over seeds"
set xlabel "points in W"
set ylabel "J(avg)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.8
set xtics ("2" 0, "4" 1, "6" 2, "11" 3) rotate by -15
set xrange [-0.5:3.5]
$p0d0 << EOD
-0.075 16.20922251 6.598076004
0.925 14.66707965 6.862741547
1.925 13.47050509 6.611563633
2.925 13.09331601 6.608053188
EOD
$p0d1 << EOD
0.075 18.55660745 7.129025992
1.075 14.30096485 6.751627721
2.075 13.95272193 6.785571539
3.075 13.72629985 6.87209453
EOD
plot $p0d0 using 1:2:3 with yerrorbars lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $p0d1 using 1:2:3 with yerrorbars lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "rdf"
reset
set title "RDF - DF on J(avg), paired by seed: mean ± s.e. of the per-seed difference"
set xlabel "points in W"
set ylabel "RDF - DF (return)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.8
set xtics ("2" 0, "4" 1, "6" 2, "11" 3) rotate by -15
set xrange [-0.5:3.5]
set arrow 99 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#444444' lw 1
$p1d0 << EOD
0 2.347384947 1.235328196
1 -0.3661147966 0.1122763799
2 0.4822168441 1.238275218
3 0.6329838414 0.9097494418
EOD
plot $p1d0 using 1:2:3 with yerrorbars lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "rdf - df"
unset multiplot
set terminal svg size 960,1000 font 'Sans,11' noenhanced
set output "docs/figures/fig11_points_cancer.svg"
set multiplot layout 2,1 title "Cancer (w_train 0.75, uniform:0.5:1): J(avg) vs |W|, λ = 1\n3 seeds; a seed is the same patient for DF and RDF"
reset
set title "J(avg) over P(w): mean ± s.e. over seeds"
set xlabel "points in W"
set ylabel "J(avg)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.8
set xtics ("2" 0, "4" 1, "6" 2, "11" 3) rotate by -15
set xrange [-0.5:3.5]
$p0d0 << EOD
-0.075 16.20922251 6.598076004
0.925 14.66707965 6.862741547
1.925 13.47050509 6.611563633
2.925 13.09331601 6.608053188
EOD
$p0d1 << EOD
0.075 18.55660745 7.129025992
1.075 14.30096485 6.751627721
2.075 13.95272193 6.785571539
3.075 13.72629985 6.87209453
EOD
plot $p0d0 using 1:2:3 with yerrorbars lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $p0d1 using 1:2:3 with yerrorbars lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "rdf"
reset
set title "RDF - DF on J(avg), paired by seed: mean ± s.e. of the per-seed difference"
set xlabel "points in W"
set ylabel "RDF - DF (return)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.8
set xtics ("2" 0, "4" 1, "6" 2, "11" 3) rotate by -15
set xrange [-0.5:3.5]
set arrow 99 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#444444' lw 1
$p1d0 << EOD
0 2.347384947 1.235328196
1 -0.3661147966 0.1122763799
2 0.4822168441 1.238275218
3 0.6329838414 0.9097494418
EOD
plot $p1d0 using 1:2:3 with yerrorbars lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "rdf - df"
unset multiplot
