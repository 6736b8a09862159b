# Time against face count, log-log: each stage over the grid series (lines), and the
# after-load and total times of the generated and real parts (points).
#   gnuplot -e "datadir='docs/bench'" tests/bench/plot.gp
if (!exists("datadir")) datadir = "docs/bench"
set terminal pngcairo size 1200,800 font "sans,11"
set output datadir."/time_vs_faces.png"
set title "shellseg: time against face count (wall clock, minimum of 3 repetitions, one core)"
set xlabel "faces"
set ylabel "ms"
set logscale xy
set grid xtics ytics mxtics mytics lw 0.5 lc rgb "#dddddd"
set key outside right top
set format y "%g"
grid = datadir."/grid_stages.dat"
# Columns of grid_stages.dat (make_report.py STAGES): 1 faces, 2 topology, 3 edges,
# 4 tessellation, 5 face_geometry, 6 fillets, 7 holes, 8 bvh, 9 separation, 10 transition,
# 11 inner, 12 outer, 13 groups, 14 after_load, 15 total.
plot grid using 1:15 with linespoints lw 2 pt 7 title "grid: total", \
     grid using 1:14 with linespoints lw 2 pt 5 title "grid: after load", \
     grid using 1:4 with linespoints lw 1 title "grid: tessellation", \
     grid using 1:2 with linespoints lw 1 title "grid: topology", \
     grid using 1:3 with linespoints lw 1 title "grid: edges", \
     grid using 1:5 with linespoints lw 1 title "grid: face geometry", \
     grid using 1:8 with linespoints lw 1 title "grid: bvh", \
     grid using 1:9 with linespoints lw 1 title "grid: separation", \
     grid using 1:7 with linespoints lw 1 title "grid: holes", \
     grid using 1:11 with linespoints lw 1 title "grid: inner", \
     grid using 1:12 with linespoints lw 1 title "grid: outer", \
     grid using 1:6 with linespoints lw 1 title "grid: fillets", \
     grid using 1:13 with linespoints lw 1 title "grid: groups", \
     x/1000.0*30 with lines dt 2 lc rgb "#888888" title "slope 1 (30 ms at 1000)", \
     datadir."/real_parts.dat" using 1:4 with points pt 9 ps 1.3 lc rgb "#d62728" title "real: total", \
     datadir."/real_parts.dat" using 1:2 with points pt 8 ps 1.3 lc rgb "#d62728" title "real: after load", \
     datadir."/gen_parts.dat" using 1:4 with points pt 13 ps 1.2 lc rgb "#2ca02c" title "gen: total", \
     datadir."/gen_parts.dat" using 1:2 with points pt 12 ps 1.2 lc rgb "#2ca02c" title "gen: after load"
