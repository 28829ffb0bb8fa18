set terminal pngcairo size 1680,1140 font 'sans,9' noenhanced
set output 'loo_1.png'
set datafile separator ','
set key autotitle columnhead
set multiplot layout 3,4 title 'wave 1: emulator (leave-one-out, +- 2 sd) against the runs'
set xlabel 'run value'
set ylabel 'emulator'
set size ratio -1
set title 'haff_werner: S=0@2000 (not valid)'
plot '../loo_1.csv' using ($1==1?$5:1/0):($1==1?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'haff_werner: W=0@200 (valid)'
plot '../loo_1.csv' using ($1==2?$5:1/0):($1==2?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'haff_werner: W@10000 (not valid)'
plot '../loo_1.csv' using ($1==3?$5:1/0):($1==3?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'haff_werner: surface@10000 (not valid)'
plot '../loo_1.csv' using ($1==4?$5:1/0):($1==4?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'cundall_strack: S=0@2000 (not valid)'
plot '../loo_1.csv' using ($1==5?$5:1/0):($1==5?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'cundall_strack: W=0@200 (not valid)'
plot '../loo_1.csv' using ($1==6?$5:1/0):($1==6?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'cundall_strack: W@10000 (valid)'
plot '../loo_1.csv' using ($1==7?$5:1/0):($1==7?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'cundall_strack: surface@10000 (valid)'
plot '../loo_1.csv' using ($1==8?$5:1/0):($1==8?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'haff_werner_paper_slip: S=0@2000 (valid)'
plot '../loo_1.csv' using ($1==9?$5:1/0):($1==9?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'haff_werner_paper_slip: W=0@200 (valid)'
plot '../loo_1.csv' using ($1==10?$5:1/0):($1==10?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'haff_werner_paper_slip: W@10000 (not valid)'
plot '../loo_1.csv' using ($1==11?$5:1/0):($1==11?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
set title 'haff_werner_paper_slip: surface@10000 (valid)'
plot '../loo_1.csv' using ($1==12?$5:1/0):($1==12?$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines lc 'grey' notitle
unset multiplot
