# The scaling plots of PERFORMANCE.md from the .dat files tools/bench/scaling_plots.sh writes.
# Usage: gnuplot -e "dir='docs/performance'" tools/bench/scaling.gp
set terminal pngcairo noenhanced size 720,480 font ",10"
set grid
set key top left
set logscale xy
set autoscale xfix

set output dir."/scaling_update_samples.png"
set title "Filter update (RISF, marching caster, 61 beams) against the sample count"
set xlabel "samples"
set ylabel "ms per update"
plot dir."/scaling_update_samples.dat" using 1:2 with linespoints lw 2 pt 7 title "measured"

set output dir."/scaling_update_beams.png"
set title "Filter update (RISF, marching caster, 1000 samples) against the beam count"
set xlabel "beams per scan"
set ylabel "ms per update"
plot dir."/scaling_update_beams.dat" using 1:2 with linespoints lw 2 pt 7 title "measured"

set output dir."/scaling_sim_walkers.png"
set title "Simulation of the hall (Jinny, 181-beam LRF at 10 Hz) against the walkers"
set xlabel "walking pedestrians (0 drawn at 1)"
set ylabel "ms per simulated second"
plot dir."/scaling_sim_walkers.dat" using ($1 < 1 ? 1 : $1):2 with linespoints lw 2 pt 7 \
       title "measured", \
     1.0 with lines dt 2 lc rgb "#aa0000" title "1000x real time"

set output dir."/scaling_cast_map_size.png"
set title "Ray casting, 1000 poses x 181 beams, 25 m, against the map's side (tiled halls)"
set xlabel "side of the square map (m), 0.05 m cells"
set ylabel "ms"
plot dir."/scaling_cast_map_size.dat" using (strcol(1) eq "marching" ? $2 : NaN):3 \
       with linespoints lw 2 pt 7 title "marching: one batch", \
     "" using (strcol(1) eq "exact" ? $2 : NaN):3 with linespoints lw 2 pt 5 title "exact DDA: one batch", \
     "" using (strcol(1) eq "marching" ? $2 : NaN):4 with linespoints lw 2 pt 9 dt 3 \
       title "marching: table build (once per map)"
