set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig5_percentile_toy.png"
set title "Toy: percentile of return within the range of all methods, over w in [0.5, 1] and seeds (paper Fig 5)"
set xlabel "percentile of return (bin centre)"
set ylabel "count of (w, seed) pairs"
set grid
set key outside right top box
$d0 << EOD
5 100
15 0
25 0
35 0
45 0
55 0
65 0
75 0
85 0
95 10
EOD
$d1 << EOD
5 20
15 0
25 0
35 0
45 0
55 0
65 1
75 3
85 36
95 50
EOD
$d2 << EOD
5 19
15 0
25 0
35 0
45 0
55 0
65 0
75 0
85 0
95 91
EOD
$d3 << EOD
5 0
15 0
25 0
35 0
45 0
55 0
65 0
75 0
85 0
95 110
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig5_percentile_toy.svg"
set title "Toy: percentile of return within the range of all methods, over w in [0.5, 1] and seeds (paper Fig 5)"
set xlabel "percentile of return (bin centre)"
set ylabel "count of (w, seed) pairs"
set grid
set key outside right top box
$d0 << EOD
5 100
15 0
25 0
35 0
45 0
55 0
65 0
75 0
85 0
95 10
EOD
$d1 << EOD
5 20
15 0
25 0
35 0
45 0
55 0
65 1
75 3
85 36
95 50
EOD
$d2 << EOD
5 19
15 0
25 0
35 0
45 0
55 0
65 0
75 0
85 0
95 91
EOD
$d3 << EOD
5 0
15 0
25 0
35 0
45 0
55 0
65 0
75 0
85 0
95 110
EOD
plot $d0 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "df", $d1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "mle", $d2 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "rdf", $d3 using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "true"
