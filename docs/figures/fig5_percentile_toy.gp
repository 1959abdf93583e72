set terminal pngcairo size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig5_percentile_toy.png"
reset
set title "Toy: percentile of each method's return within the range of all methods at each w (paper Fig 5)\nw over the quadrature points of uniform:0.5:1, every seed; bars side by side per bin"
set xlabel "percentile of return (bin of 10 points)"
set ylabel "count of (w, seed) pairs"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.1
set yrange [0:*]
set style fill solid 0.75 border lc rgb '#333333'
set boxwidth 2 absolute
$d0 << EOD
2 100
12 0
22 0
32 0
42 0
52 0
62 0
72 0
82 0
92 10
EOD
$d1 << EOD
4 20
14 0
24 0
34 0
44 0
54 0
64 1
74 3
84 36
94 50
EOD
$d2 << EOD
6 0
16 0
26 0
36 0
46 0
56 0
66 0
76 0
86 0
96 110
EOD
$d3 << EOD
8 19
18 0
28 0
38 0
48 0
58 0
68 0
78 0
88 0
98 91
EOD
plot $d0 using 1:2 with boxes fc rgb '#D55E00' title "df", \
     $d1 using 1:2 with boxes fc rgb '#0072B2' title "mle", \
     $d2 using 1:2 with boxes fc rgb '#000000' title "true", \
     $d3 using 1:2 with boxes fc rgb '#00664A' title "rdf λ=0"
set terminal svg size 960,600 font 'Sans,11' noenhanced
set output "docs/figures/fig5_percentile_toy.svg"
reset
set title "Toy: percentile of each method's return within the range of all methods at each w (paper Fig 5)\nw over the quadrature points of uniform:0.5:1, every seed; bars side by side per bin"
set xlabel "percentile of return (bin of 10 points)"
set ylabel "count of (w, seed) pairs"
set grid
set key outside below center horizontal Left reverse box height 0.6
set bmargin 7.1
set yrange [0:*]
set style fill solid 0.75 border lc rgb '#333333'
set boxwidth 2 absolute
$d0 << EOD
2 100
12 0
22 0
32 0
42 0
52 0
62 0
72 0
82 0
92 10
EOD
$d1 << EOD
4 20
14 0
24 0
34 0
44 0
54 0
64 1
74 3
84 36
94 50
EOD
$d2 << EOD
6 0
16 0
26 0
36 0
46 0
56 0
66 0
76 0
86 0
96 110
EOD
$d3 << EOD
8 19
18 0
28 0
38 0
48 0
58 0
68 0
78 0
88 0
98 91
EOD
plot $d0 using 1:2 with boxes fc rgb '#D55E00' title "df", \
     $d1 using 1:2 with boxes fc rgb '#0072B2' title "mle", \
     $d2 using 1:2 with boxes fc rgb '#000000' title "true", \
     $d3 using 1:2 with boxes fc rgb '#00664A' title "rdf λ=0"
