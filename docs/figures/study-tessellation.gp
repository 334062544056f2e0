# Written by glint sweep. Regenerate the PNG in this directory with: gnuplot study-tessellation.gp
csv = "study-tessellation.csv"
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 1200,931 enhanced font "Sans,17" linewidth 1.5
} else {
    set terminal png size 1200,931 enhanced
}
set output "study-tessellation.png"
set encoding utf8
set datafile separator ","
set logscale xy
set format y "%g"
set grid xtics ytics mxtics mytics lc rgb "#e4e4e4"
set tics nomirror out
set style data linespoints
set linetype 1 lc rgb "#0072B2" lw 2 pt 7 ps 1.4 dt 1
set linetype 2 lc rgb "#D55E00" lw 2 pt 7 ps 1.4 dt 1
set linetype 3 lc rgb "#009E73" lw 2 pt 7 ps 1.4 dt 1
set linetype 4 lc rgb "#0072B2" lw 2 pt 5 ps 1.4 dt 2
set linetype 5 lc rgb "#D55E00" lw 2 pt 5 ps 1.4 dt 2
set linetype 6 lc rgb "#009E73" lw 2 pt 5 ps 1.4 dt 2
set ylabel "max error against the truth [LSB = 1/255]" offset 0.5,0
set multiplot title "Gouraud vs per-fragment models as the mesh is refined (128x128 px, llvmpipe)" noenhanced font ",18"
set tmargin at screen 0.9313
set bmargin at screen 0.3512
set lmargin at screen 0.105
set rmargin at screen 0.49
unset key
set format x "10^{%T}"
set xlabel "mesh vertices V"
plot \
    csv every ::1 using (strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN) lt 1 notitle, \
    csv every ::1 using (strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,0.8 font ",13" tc rgb "#0072B2" notitle, \
    csv every ::1 using (strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN) lt 2 notitle, \
    csv every ::1 using (strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,-0.8 font ",13" tc rgb "#D55E00" notitle, \
    csv every ::1 using (strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN) lt 3 notitle, \
    csv every ::1 using (strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,0.8 font ",13" tc rgb "#009E73" notitle, \
    csv every ::1 using (strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN) lt 4 notitle, \
    csv every ::1 using (strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,-0.8 font ",13" tc rgb "#0072B2" notitle, \
    csv every ::1 using (strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN) lt 5 notitle, \
    csv every ::1 using (strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,0.8 font ",13" tc rgb "#D55E00" notitle, \
    csv every ::1 using (strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN) lt 6 notitle, \
    csv every ::1 using (strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $4 : NaN):(strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,-0.8 font ",13" tc rgb "#009E73" notitle
set lmargin at screen 0.585
set rmargin at screen 0.975
set format x "%g"
set xlabel "GL render + readback t [ms, median of 9]"
set ylabel ""
set key at screen 0.04,0.2352 left top vertical maxcols 1 Left reverse samplen 3 spacing 1.1 nobox font ",17" title "least-squares fits on log-log axes over tessellation 32..512" noenhanced
plot \
    csv every ::1 using (strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN) lt 1 title "sphere-coarse: gouraud vs phong:   max ∝ V^{-0.81}, t^{-0.96};   t ∝ V^{+0.83}", \
    csv every ::1 using (strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,0.8 font ",13" tc rgb "#0072B2" notitle, \
    csv every ::1 using (strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN) lt 2 title "sphere-coarse: gouraud vs blinn-phong:   max ∝ V^{-0.05}, t^{-0.05};   t ∝ V^{+0.93}", \
    csv every ::1 using (strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,-0.8 font ",13" tc rgb "#D55E00" notitle, \
    csv every ::1 using (strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN) lt 3 title "sphere-coarse: phong vs phong:   max ∝ V^{0.00}, t^{0.00};   t ∝ V^{+0.77}", \
    csv every ::1 using (strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/sphere-coarse" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,0.8 font ",13" tc rgb "#009E73" notitle, \
    csv every ::1 using (strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN) lt 4 title "torus-directional: gouraud vs phong:   max ∝ V^{-0.78}, t^{-1.00};   t ∝ V^{+0.77}", \
    csv every ::1 using (strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "gouraud vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,-0.8 font ",13" tc rgb "#0072B2" notitle, \
    csv every ::1 using (strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN) lt 5 title "torus-directional: gouraud vs blinn-phong:   max ∝ V^{-0.05}, t^{-0.06};   t ∝ V^{+0.81}", \
    csv every ::1 using (strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "gouraud vs blinn-phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,0.8 font ",13" tc rgb "#D55E00" notitle, \
    csv every ::1 using (strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN) lt 6 title "torus-directional: phong vs phong:   max ∝ V^{0.00}, t^{0.00};   t ∝ V^{+0.66}", \
    csv every ::1 using (strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $12 : NaN):(strcol(1) eq "phong vs phong" && strcol(14) eq "gouraud/torus-directional" && strcol(17) eq "ok" ? $9 : NaN):(sprintf("%g", $3)) with labels offset char 0.7,-0.8 font ",13" tc rgb "#009E73" notitle
unset multiplot
