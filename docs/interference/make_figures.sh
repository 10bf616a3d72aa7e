#!/usr/bin/env bash
# Draws the figures of docs/interference.md from the outputs of the two full studies:
#   skinsim study studies/interference-strength.yaml -o S
#   skinsim study studies/interference.yaml -o G
#   bash docs/interference/make_figures.sh S G
# (gnuplot in batch, svg terminal; the runner's own plots are in S/plots and G/plots).
set -euo pipefail
S="$1"; G="$2"; here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
# Columns by header name (units in brackets ignored) -> whitespace table on stdout.
pick() {  # csv, then column names
  local csv="$1"; shift
  awk -F, -v names="$*" 'NR == 1 {
      n = split(names, want, " ");
      for (i = 1; i <= NF; ++i) { h = $i; sub(/ \[.*\]$/, "", h); idx[h] = i }
      for (j = 1; j <= n; ++j) col[j] = idx[want[j]]
      next }
    { line = ""; for (j = 1; j <= n; ++j) line = line (j > 1 ? " " : "") $col[j]; print line }' "$csv"
}
pick "$S/results.csv" interference.coupling_scale foreign_over_lock_threshold interference.df_hz \
  error_counts_max vco_pull_hz | sort -k1,1gr -k3,3g > "$tmp/strength.dat"
awk '{ print > ("'"$tmp"'/s_" $1 ".dat") }' "$tmp/strength.dat"
plots=""; pulls=""
for f in $(ls "$tmp"/s_*.dat | sort -t_ -k2 -gr); do
  s=$(basename "$f" .dat); s=${s#s_}; x=$(awk 'NR == 1 { printf "%.2g", $2 }' "$f")
  plots="$plots${plots:+, }'$f' using 3:(\$4 < 0.01 ? 0.01 : \$4) with linespoints title 'x$x thr'"
  pulls="$pulls${pulls:+, }'$f' using 3:5 with linespoints title 'x$x thr'"
done
gnuplot <<GP
set terminal svg size 900,560 dynamic font 'sans,12'
set output '$here/error_vs_df_strength.svg'
set title 'Victim error vs frequency difference (theta2 = 153 deg, white target at 2.5 in)'
set xlabel 'aggressor f0 - victim f0 [Hz]'; set ylabel 'max |error| over 301 samples [ADC counts]'
set logscale y; set yrange [0.05:300]; set grid; set key outside right title 'foreign light'
plot $plots, 1 with lines dt 2 lc 'black' title '1 count'
set output '$here/vco_pull_strength.svg'
set title 'Victim VCO pulling (mean frequency shift vs baseline)'
unset logscale y; set yrange [*:*]; set ylabel 'VCO pull [Hz]'
plot $pulls, x with lines dt 2 lc 'black' title 'pull = df (locked)'
GP
# Geometry study: white target, IC4 corner 1600 Hz; map over theta2 x df, and lines.
pick "$G/results.csv" interference.victim_signal.target_albedo hardware.receiver.out_corner_hz \
  interference.theta2_deg interference.df_hz error_counts_max false_detections missed_detections \
  > "$tmp/geom.dat"
awk '$1 == 0.8 && $2 == 1600 { print $3, $4, $5 }' "$tmp/geom.dat" | sort -k1,1g -k2,2g |
  awk 'NR > 1 && $1 != last { print "" } { print; last = $1 }' > "$tmp/map_white.dat"
awk '$1 == 0.05 && $2 == 1600 { print $3, $4, $6 }' "$tmp/geom.dat" | sort -k1,1g -k2,2g |
  awk 'NR > 1 && $1 != last { print "" } { print; last = $1 }' > "$tmp/map_black.dat"
awk '$1 == 0.05 && $3 == 153 { print $2, $4, $5 }' "$tmp/geom.dat" | sort -k1,1g -k2,2g > "$tmp/corner.dat"
gnuplot <<GP
set terminal svg size 900,560 dynamic font 'sans,12'
set output '$here/map_theta2_df_white.svg'
set title 'Max error [counts], victim reading a white target at 2.5 in (IC4 corner 1.6 kHz)'
set xlabel 'theta2 [deg] (angle between the links = 180 - theta2)'; set ylabel 'df [Hz]'
set view map; set pm3d map corners2color c1; set palette rgbformulae 33,13,10
splot '$tmp/map_white.dat' using 1:2:3 with pm3d notitle
set output '$here/map_theta2_df_black.svg'
set title 'False detections (of 301 samples), victim facing a black target (not detected alone)'
splot '$tmp/map_black.dat' using 1:2:3 with pm3d notitle
GP
for c in 800 1600 3200; do awk -v c=$c '$1 == c' "$tmp/corner.dat" > "$tmp/c_$c.dat"; done
gnuplot <<GP
set terminal svg size 900,560 dynamic font 'sans,12'
set output '$here/error_vs_df_corner_black.svg'
set title 'Max error vs df for three IC4 corners (theta2 = 153 deg, black target: no own detection)'
set xlabel 'df [Hz]'; set ylabel 'max |error| [counts]'; set grid; set key top right
plot '$tmp/c_800.dat' using 2:3 with linespoints title 'IC4 800 Hz', \
     '$tmp/c_1600.dat' using 2:3 with linespoints title 'IC4 1.6 kHz (reference)', \
     '$tmp/c_3200.dat' using 2:3 with linespoints title 'IC4 3.2 kHz'
GP
echo "figures written to $here"
