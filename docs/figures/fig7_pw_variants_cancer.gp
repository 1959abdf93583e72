set terminal pngcairo size 960,1000 font 'Sans,11' noenhanced
set output "docs/figures/fig7_pw_variants_cancer.png"
set multiplot layout 2,1 title "Cancer (w_train 0.75): RDF and DF for several P(w), λ = 1\n3 seeds; a seed is the same patient for DF and RDF"
reset
set title "J(avg) over P(w): mean ± s.e. over seeds"
set xlabel "P(w)"
set ylabel "J(avg)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.8
set xtics ("uniform:0.5:1" 0, "uniform:0.75:1" 1, "uniform:0.5:0.75" 2, "beta:2:2:0.5:1" 3, "uniform:0.5:0.7+uniform:0.8:1" 4) rotate by -15
set xrange [-0.5:4.5]
$p0d0 << EOD
-0.075 13.47050509 6.611563633
0.925 21.42265961 8.826316974
1.925 4.7639724 4.868878503
2.925 12.98356325 6.671497479
3.925 13.14043919 6.638787115
EOD
$p0d1 << EOD
0.075 13.95272193 6.785571539
1.075 22.48570629 8.196466413
2.075 7.249576499 5.299777782
3.075 13.74065382 7.00956112
4.075 13.81759669 6.932725391
EOD
plot $p0d0 using 1:2:3 with yerrorbars lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $p0d1 using 1:2:3 with yerrorbars lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "rdf"
reset
set title "RDF - DF on J(avg), paired by seed: mean ± s.e. of the per-seed difference"
set xlabel "P(w)"
set ylabel "RDF - DF (return)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.8
set xtics ("uniform:0.5:1" 0, "uniform:0.75:1" 1, "uniform:0.5:0.75" 2, "beta:2:2:0.5:1" 3, "uniform:0.5:0.7+uniform:0.8:1" 4) rotate by -15
set xrange [-0.5:4.5]
set arrow 99 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#444444' lw 1
$p1d0 << EOD
0 0.4822168441 1.238275218
1 1.063046678 0.6472401812
2 2.485604099 2.436483124
3 0.7570905672 0.9611666734
4 0.6771575044 0.9641846588
EOD
plot $p1d0 using 1:2:3 with yerrorbars lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "rdf - df"
unset multiplot
set terminal svg size 960,1000 font 'Sans,11' noenhanced
set output "docs/figures/fig7_pw_variants_cancer.svg"
set multiplot layout 2,1 title "Cancer (w_train 0.75): RDF and DF for several P(w), λ = 1\n3 seeds; a seed is the same patient for DF and RDF"
reset
set title "J(avg) over P(w): mean ± s.e. over seeds"
set xlabel "P(w)"
set ylabel "J(avg)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.8
set xtics ("uniform:0.5:1" 0, "uniform:0.75:1" 1, "uniform:0.5:0.75" 2, "beta:2:2:0.5:1" 3, "uniform:0.5:0.7+uniform:0.8:1" 4) rotate by -15
set xrange [-0.5:4.5]
$p0d0 << EOD
-0.075 13.47050509 6.611563633
0.925 21.42265961 8.826316974
1.925 4.7639724 4.868878503
2.925 12.98356325 6.671497479
3.925 13.14043919 6.638787115
EOD
$p0d1 << EOD
0.075 13.95272193 6.785571539
1.075 22.48570629 8.196466413
2.075 7.249576499 5.299777782
3.075 13.74065382 7.00956112
4.075 13.81759669 6.932725391
EOD
plot $p0d0 using 1:2:3 with yerrorbars lc rgb '#D55E00' dt 1 pt 7 ps 0.8 lw 2 title "df", \
     $p0d1 using 1:2:3 with yerrorbars lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "rdf"
reset
set title "RDF - DF on J(avg), paired by seed: mean ± s.e. of the per-seed difference"
set xlabel "P(w)"
set ylabel "RDF - DF (return)"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.8
set xtics ("uniform:0.5:1" 0, "uniform:0.75:1" 1, "uniform:0.5:0.75" 2, "beta:2:2:0.5:1" 3, "uniform:0.5:0.7+uniform:0.8:1" 4) rotate by -15
set xrange [-0.5:4.5]
set arrow 99 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#444444' lw 1
$p1d0 << EOD
0 0.4822168441 1.238275218
1 1.063046678 0.6472401812
2 2.485604099 2.436483124
3 0.7570905672 0.9611666734
4 0.6771575044 0.9641846588
EOD
plot $p1d0 using 1:2:3 with yerrorbars lc rgb '#009E73' dt 1 pt 6 ps 1 lw 2 title "rdf - df"
unset multiplot
