# Performance profile of final stage-4 success (share of runs at or above tau), per variant.
set terminal pngcairo size 800,500
set output 'profile_success_4.png'
set datafile separator ','
set key outside right
set xlabel 'final stage-4 success tau'
set ylabel 'share of runs >= tau'
set yrange [0:1.05]
set xrange [0:1]
plot 'profile_success_4.csv' using 1:2 with steps lw 2 title 'improved-best', 'profile_success_4.csv' using 1:3 with steps lw 2 title 'ppo', 'profile_success_4.csv' using 1:4 with steps lw 2 title 'random', 'profile_success_4.csv' using 1:5 with steps lw 2 title 'schema'
