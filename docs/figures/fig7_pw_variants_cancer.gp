set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig7_pw_variants_cancer.png"
set title "Cancer (w_train 0.75): RDF and DF for several P(w), λ = 1"
set xlabel "P(w)"
set ylabel "J(avg) over P(w), mean ± std over seeds"
set grid
set key outside right top box
set xtics ("uniform:0.5:1" 0, "uniform:0.75:1" 1, "uniform:0.5:0.75" 2, "beta:2:2:0.5:1" 3, "uniform:0.5:1;exclude=train" 4) rotate by -20
set xrange [-0.5:4.5]
$d0 << EOD
0 13.47050509 11.45156413
1 21.42265961 15.28762944
2 4.7639724 8.433144943
3 12.98356325 11.5553726
4 13.47050509 11.45156413
EOD
$d1 << EOD
0 13.95272193 11.75295466
1 22.48570629 14.19669627
2 7.249576499 9.179484387
3 13.74065382 12.140916
4 13.95272193 11.75295466
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "df", $d1 using 1:2:3 with yerrorlines lw 2 title "rdf"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig7_pw_variants_cancer.svg"
set title "Cancer (w_train 0.75): RDF and DF for several P(w), λ = 1"
set xlabel "P(w)"
set ylabel "J(avg) over P(w), mean ± std over seeds"
set grid
set key outside right top box
set xtics ("uniform:0.5:1" 0, "uniform:0.75:1" 1, "uniform:0.5:0.75" 2, "beta:2:2:0.5:1" 3, "uniform:0.5:1;exclude=train" 4) rotate by -20
set xrange [-0.5:4.5]
$d0 << EOD
0 13.47050509 11.45156413
1 21.42265961 15.28762944
2 4.7639724 8.433144943
3 12.98356325 11.5553726
4 13.47050509 11.45156413
EOD
$d1 << EOD
0 13.95272193 11.75295466
1 22.48570629 14.19669627
2 7.249576499 9.179484387
3 13.74065382 12.140916
4 13.95272193 11.75295466
EOD
plot $d0 using 1:2:3 with yerrorlines lw 2 title "df", $d1 using 1:2:3 with yerrorlines lw 2 title "rdf"
