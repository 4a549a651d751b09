# pushrod-axle: Pareto front. Redraw: gnuplot front/front.gp > front/front.svg
set terminal svg size 600,600 dynamic enhanced font 'sans,10'
$front << EOD
0.0586752014 35.60384114
0.0656889527 32.13773916
0.1214496502 1.80683969
0.1288723311 1.424747228
0.2020082367 0.04397139142
0.2033807906 0.04032055169
0.2200826503 0.02638567616
7.394892231 0.003072496992
13.69349943 0
EOD
$initial << EOD
13.69349943 0
EOD
set multiplot layout 2,2 title 'pushrod-axle: Pareto front'
set grid
unset key
set tics font ',8'
unset xlabel
unset ylabel
set border 0
unset tics
unset grid
set label 1 'rms\_bump:coilover\_motion\_ratio\_left [tolerances]' at graph 0.5, graph 0.5 center font ',11'
plot [0:1][0:1] NaN notitle
unset label 1
set border
set tics
set grid
set key top right box opaque font ',8'
set xlabel 'rms\_bump:rocker\_angle\_deg\_left [tolerances]' font ',8'
set ylabel 'rms\_bump:coilover\_motion\_ratio\_left [tolerances]' font ',8'
plot $front using 2:1 with points pt 7 ps 0.5 lc rgb '#1f77b4' title 'front design (front.csv number)', $front using 2:1:(sprintf('%d', $0)) with labels offset 0.7,0.5 font ',7' tc rgb '#1f77b4' notitle, $initial using 2:1 with points pt 2 ps 1.5 lw 2 lc rgb 'black' title 'initial design'
unset key
set xlabel 'rms\_bump:coilover\_motion\_ratio\_left [tolerances]' font ',8'
set ylabel 'rms\_bump:rocker\_angle\_deg\_left [tolerances]' font ',8'
plot $front using 1:2 with points pt 7 ps 0.5 lc rgb '#1f77b4' title 'front design (front.csv number)', $front using 1:2:(sprintf('%d', $0)) with labels offset 0.7,0.5 font ',7' tc rgb '#1f77b4' notitle, $initial using 1:2 with points pt 2 ps 1.5 lw 2 lc rgb 'black' title 'initial design'
unset xlabel
unset ylabel
set border 0
unset tics
unset grid
set label 1 'rms\_bump:rocker\_angle\_deg\_left [tolerances]' at graph 0.5, graph 0.5 center font ',11'
plot [0:1][0:1] NaN notitle
unset label 1
set border
set tics
set grid
unset multiplot
