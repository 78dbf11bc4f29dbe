# dsloc sweep report plot of /work/main/scenarios/sweeps/thresholds.yaml (spec f4f9c9a592b83a34). Restyle at will, then: gnuplot thresholds.gp (from this folder)
if (!exists("dat")) dat = "thresholds.dat"
if (!exists("png")) png = "thresholds.png"
if (!exists("svg")) svg = "thresholds.svg"
set key outside bottom center horizontal
set grid front lc rgb "#dddddd"
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo noenhanced size 1120,880 font ",9"; set output png }
  if (t == 2) { set terminal svg noenhanced size 1120,880 font "sans,9"; set output svg }
  set multiplot layout 2,2 title "dsloc sweep /work/main/scenarios/sweeps/thresholds.yaml"
  set xrange [25:75]; set yrange [25:75]
  set xtics (30, 40, 50, 60, 70); set ytics (30, 40, 50, 60, 70)
  set xlabel "thresholds.corruption_percent"; set ylabel "thresholds.reliability_percent"
  set label 1 "" at 50,50 point pt 6 ps 9 lw 2 lc rgb "black" front
  set palette defined (0 "#d73027", 50 "#fee08b", 100 "#1a9850")
  set cbrange [0:100]; set cblabel "success %"
  set title "fig8_crowd.yaml: success % [Wilson 95 %], circle: paper default"
  plot dat index 0 using 1:2:3:4:5:6:7 with boxxyerror fs solid 1.0 noborder lc palette notitle, \
       dat index 0 using 1:2:(sprintf("%.0f%%\n[%.0f, %.0f]", $7, $8, $9)) with labels font ",8" notitle
  set palette defined (0 "#ffffe5", 1 "#fec44f", 2 "#d95f0e")
  set cbrange [*:*]; set cblabel "max_error_m"
  set title "fig8_crowd.yaml: max_error_m (median)"
  plot dat index 0 using 1:2:3:4:5:6:11 with boxxyerror fs solid 1.0 noborder lc palette notitle, \
       dat index 0 using 1:2:(sprintf("%.3g", $11)) with labels font ",8" notitle
  unset label 1
  set xrange [25:75]; set yrange [25:75]
  set xtics (30, 40, 50, 60, 70); set ytics (30, 40, 50, 60, 70)
  set xlabel "thresholds.corruption_percent"; set ylabel "thresholds.reliability_percent"
  set label 1 "" at 50,50 point pt 6 ps 9 lw 2 lc rgb "black" front
  set palette defined (0 "#d73027", 50 "#fee08b", 100 "#1a9850")
  set cbrange [0:100]; set cblabel "success %"
  set title "fig6_global_to_local.yaml: success % [Wilson 95 %], circle: paper default"
  plot dat index 1 using 1:2:3:4:5:6:7 with boxxyerror fs solid 1.0 noborder lc palette notitle, \
       dat index 1 using 1:2:(sprintf("%.0f%%\n[%.0f, %.0f]", $7, $8, $9)) with labels font ",8" notitle
  set palette defined (0 "#ffffe5", 1 "#fec44f", 2 "#d95f0e")
  set cbrange [*:*]; set cblabel "max_error_m"
  set title "fig6_global_to_local.yaml: max_error_m (median)"
  plot dat index 1 using 1:2:3:4:5:6:11 with boxxyerror fs solid 1.0 noborder lc palette notitle, \
       dat index 1 using 1:2:(sprintf("%.3g", $11)) with labels font ",8" notitle
  unset label 1
  unset multiplot
  set output
}
