# SPDX-License-Identifier: MIT
# The charts of the README, from the CSV files `illum bench` writes.
# Run by scripts/charts: gnuplot -e "data='DIR'; images='DIR'" docs/charts/charts.gp
set datafile separator ","
set terminal pngcairo size 900,560 font "DejaVu Sans,11"
set key outside right top
set grid lc rgb "#dddddd"
programs = "flat gouraud gouraud-blinn phong blinn phong-unnormalized"
colors = "#777777 #d95f02 #e6ab02 #1b9e77 #7570b3 #a6761d"

# "80", "960", "9.8k", "99k": a point's triangles, Gouraud's to its left and Phong's to its right.
tris(n) = n < 1000 ? sprintf("%d", n) : (n < 10000 ? sprintf("%.1fk", n / 1000.0) : sprintf("%.0fk", n / 1000.0))

# 1. Error against cost: one line per program across tessellations, one chart per light count.
do for [lights in "1 4 8 16"] {
  set output sprintf("%s/chart-error-vs-cost-%s-lights.png", images, lights)
  set title sprintf("Error against cost, %s light(s), 640x360: each point a tessellation, labelled with its triangles", lights)
  set xlabel "cost: median frame time (ms, wall clock around glFinish)"
  set ylabel "RMSE against the exact sphere, own lobe (8-bit linear levels)"
  set logscale xy
  plot for [i=2:6] sprintf("< awk -F, '$1 == \"%s\" && $4 == %s' %s/bench.csv", word(programs, i), lights, data) \
       using 8:13 with linespoints lw 2 pt 7 lc rgb word(colors, i) title word(programs, i), \
       for [i=2:2] sprintf("< awk -F, '$1 == \"%s\" && $4 == %s' %s/bench.csv", word(programs, i), lights, data) \
       using 8:13:(tris($2)) with labels right offset -1,0.4 font ",9" tc rgb word(colors, i) notitle, \
       for [i=4:4] sprintf("< awk -F, '$1 == \"%s\" && $4 == %s' %s/bench.csv", word(programs, i), lights, data) \
       using 8:13:(tris($2)) with labels left offset 1,-0.4 font ",9" tc rgb word(colors, i) notitle
  unset logscale
}

# 2. Highlight kept against tessellation, per shininess.
set output sprintf("%s/chart-highlight-vs-tessellation.png", images)
set title "Share of the true specular peak the frame keeps (one light, 640x360)"
set xlabel "triangles"
set ylabel "highlight kept"
set logscale x
set yrange [0:1.05]
shininess = "8 32 128 512"
plot for [i=1:4] sprintf("< awk -F, '$1 == \"gouraud\" && $4 == %s' %s/highlight.csv", word(shininess, i), data) \
       using 3:5 with linespoints lw 2 pt 7 title sprintf("Gouraud, n = %s", word(shininess, i)), \
     for [i=1:4] sprintf("< awk -F, '$1 == \"phong\" && $4 == %s' %s/highlight.csv", word(shininess, i), data) \
       using 3:5 with lines dt 2 lw 1 lc rgb "#1b9e77" title (i == 1 ? "Phong, every n" : "")
unset logscale
set yrange [*:*]

# 3. The Blinn exponent rule.
set output sprintf("%s/chart-blinn-rule.png", images)
set title "Lobe error of Blinn(m n) against Phong(n), n = 32"
set xlabel "angle between L and V at the peak, psi (degrees)"
set ylabel "relative L2 error of the lobe"
set y2label "best m"
set y2tics
set ytics nomirror
plot sprintf("%s/blinn_rule.csv", data) using 1:2 with linespoints lw 2 pt 7 title "m = 4 (the lecture notes' rule)", \
     "" using 1:4 with linespoints lw 2 pt 5 title "at the best m", \
     "" using 1:3 axes x1y2 with lines dt 2 lw 2 title "best m (right axis)"
unset y2tics
unset y2label
set ytics mirror

# 4. Energy: directional albedo against incidence.
set output sprintf("%s/chart-albedo.png", images)
set title "Directional albedo of the specular term (k_s = 1, normalized lobes)"
set xlabel "angle of incidence (degrees)"
set ylabel "reflected / arriving"
set yrange [0:3]
plot sprintf("%s/albedo.csv", data) using 1:3 with lines lw 2 title "Phong (4), n = 8", \
     "" using 1:4 with lines lw 2 title "Phong (4), n = 32", \
     "" using 1:5 with lines lw 2 title "Phong (4), n = 128", \
     "" using 1:6 with lines lw 2 title "Blinn (4), (10), n = 32", \
     "" using 1:7 with lines lw 3 dt 3 lc rgb "#8a5a00" title "Blinn (4), (10e), n = 32", \
     "" using 1:10 with lines lw 2 dt 4 title "Phong (4b), n = 32", \
     "" using 1:11 with lines lw 2 dt 5 title "Blinn (4b), (10e), n = 32", \
     1 with lines dt 2 lc rgb "black" title "energy conserved"
