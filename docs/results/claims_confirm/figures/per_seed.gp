# Per-seed values of each claim's tests (A filled, B open), one panel per claim.
set terminal pngcairo size 1000,1300
set output 'per_seed.png'
set datafile separator ','
set multiplot layout 5,1
set key outside right
set title 'claim 1 (Fig. 5, stage 4): holds'
set xlabel 'training seed'
plot 'per_seed.csv' using ($1==1 && $2==0 ? $3 : 1/0):4 with points pt 7 title 'improved-best success_4', 'per_seed.csv' using ($1==1 && $2==0 ? $3 : 1/0):5 with points pt 6 title 'ppo', 'per_seed.csv' using ($1==1 && $2==1 ? $3 : 1/0):4 with points pt 7 title 'improved-best success_4', 'per_seed.csv' using ($1==1 && $2==1 ? $3 : 1/0):5 with points pt 6 title 'schema', 'per_seed.csv' using ($1==1 && $2==2 ? $3 : 1/0):4 with points pt 7 title 'improved-best success_4', 'per_seed.csv' using ($1==1 && $2==2 ? $3 : 1/0):5 with points pt 6 title 'random'
set title 'claim 3 (Fig. 4): holds'
set xlabel 'training seed'
plot 'per_seed.csv' using ($1==3 && $2==0 ? $3 : 1/0):4 with points pt 7 title 'improved-best return_area', 'per_seed.csv' using ($1==3 && $2==0 ? $3 : 1/0):5 with points pt 6 title 'ppo', 'per_seed.csv' using ($1==3 && $2==1 ? $3 : 1/0):4 with points pt 7 title 'improved-best return_area', 'per_seed.csv' using ($1==3 && $2==1 ? $3 : 1/0):5 with points pt 6 title 'schema', 'per_seed.csv' using ($1==3 && $2==2 ? $3 : 1/0):4 with points pt 7 title 'improved-best return_area', 'per_seed.csv' using ($1==3 && $2==2 ? $3 : 1/0):5 with points pt 6 title 'random'
set title 'claim 2 (Fig. 6): holds'
set xlabel 'training seed'
plot 'per_seed.csv' using ($1==2 && $2==0 ? $3 : 1/0):4 with points pt 7 title 'improved-best samples_2', 'per_seed.csv' using ($1==2 && $2==0 ? $3 : 1/0):5 with points pt 6 title 'traditional-best', 'per_seed.csv' using ($1==2 && $2==1 ? $3 : 1/0):4 with points pt 7 title 'improved-best samples_3', 'per_seed.csv' using ($1==2 && $2==1 ? $3 : 1/0):5 with points pt 6 title 'traditional-best', 'per_seed.csv' using ($1==2 && $2==2 ? $3 : 1/0):4 with points pt 7 title 'improved-best samples_4', 'per_seed.csv' using ($1==2 && $2==2 ? $3 : 1/0):5 with points pt 6 title 'traditional-best'
set title 'claim 5 (Fig. 5, stages 2-4): does not hold'
set xlabel 'training seed'
plot 'per_seed.csv' using ($1==5 && $2==0 ? $3 : 1/0):4 with points pt 7 title 'schema success_2_4', 'per_seed.csv' using ($1==5 && $2==0 ? $3 : 1/0):5 with points pt 6 title 'ppo'
set title 'claim 4 (Fig. 7): underpowered'
set xlabel 'training seed'
plot 'per_seed.csv' using ($1==4 && $2==0 ? $3 : 1/0):4 with points pt 7 title 'improved-best return_area', 'per_seed.csv' using ($1==4 && $2==0 ? $3 : 1/0):5 with points pt 6 title 'improved-best-no-undersampling'
unset multiplot
