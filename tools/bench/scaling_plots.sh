#!/usr/bin/env bash
# Runs the scaling benchmarks (filter update against samples and beams, simulation against
# walkers, ray casting against map size) on one core and draws their PNG plots with gnuplot.
# Usage: tools/bench/scaling_plots.sh [--quick] [BUILD_DIR] [OUT_DIR]
#   BUILD_DIR  default build/release;  OUT_DIR  default docs/performance (of this checkout)
#   --quick    every benchmark for about 10 ms only (checks the pipeline, not the speed)
# Writes OUT_DIR/scaling_{update_samples,update_beams,sim_walkers,cast_map_size}.{dat,png}.
set -euo pipefail

quick=0
if [ "${1:-}" = "--help" ] || [ "${1:-}" = "-h" ]; then
  sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
if [ "${1:-}" = "--quick" ]; then quick=1; shift; fi
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build/release}"
out="${2:-$root/docs/performance}"
bench="$build/tools/bench"
for b in core_filter_update_bench dsloc_sim_bench core_ray_cast_bench; do
  if [ ! -x "$bench/$b" ]; then
    echo "scaling_plots: $bench/$b not found (build $build first)" >&2
    exit 2
  fi
done
command -v gnuplot >/dev/null || { echo "scaling_plots: gnuplot not found" >&2; exit 2; }
mkdir -p "$out"
tmp="$(mktemp -d)"
mkdir "$tmp/plots"
trap 'rm -rf "$tmp"' EXIT

pin=()
if command -v taskset >/dev/null && taskset -c 0 true 2>/dev/null; then pin=(taskset -c 0); fi
min_time=0.2
if [ "$quick" = 1 ]; then min_time=0.01; fi
run() {  # run NAME PROGRAM FILTER: CSV of the benchmarks to $tmp/NAME.csv, progress on stderr
  echo "scaling_plots: $2 ($3)" >&2
  ${pin[@]+"${pin[@]}"} "$bench/$2" --benchmark_filter="$3" --benchmark_out="$tmp/$1.csv" \
    --benchmark_out_format=csv --benchmark_min_time="$min_time" >/dev/null
}
run update core_filter_update_bench 'BM_UpdateScaling'
run sim dsloc_sim_bench 'BM_HallOneSimSecond'
run cast core_ray_cast_bench 'BM_CastMapSize'

# cols FILE COLUMN...: the named CSV columns (benchmark name without quotes first) of every row.
cols() {
  local file="$1"
  shift
  awk -F, -v want="$*" '
    /^name,/ { for (i = 1; i <= NF; ++i) { h = $i; gsub(/"/, "", h); at[h] = i }
               n = split(want, w, " "); header = 1
               for (k = 1; k <= n; ++k) if (!(w[k] in at)) {
                 print "scaling_plots: no column " w[k] " in " FILENAME > "/dev/stderr"; exit 1 }
               next }
    header && /^"/ { line = ""; for (k = 1; k <= n; ++k) { v = $(at[w[k]]); gsub(/"/, "", v)
                     line = line (k > 1 ? " " : "") v } print line }' "$file"
}
cols "$tmp/update.csv" beams samples real_time | awk '$1 == 61 && !seen[$2]++ { print $2, $3 }' | sort -g \
  >"$tmp/plots/scaling_update_samples.dat"
cols "$tmp/update.csv" samples beams real_time | awk '$1 == 1000 && !seen[$2]++ { print $2, $3 }' | sort -g \
  >"$tmp/plots/scaling_update_beams.dat"
cols "$tmp/sim.csv" pedestrians real_time | sort -g >"$tmp/plots/scaling_sim_walkers.dat"
cols "$tmp/cast.csv" name side_m real_time build_ms |
  awk '{ split($1, p, "/"); print p[2], $2, $3, $4 }' >"$tmp/plots/scaling_cast_map_size.dat"
for f in update_samples update_beams sim_walkers cast_map_size; do
  if [ ! -s "$tmp/plots/scaling_$f.dat" ]; then
    echo "scaling_plots: no rows for $f (benchmark output changed?)" >&2
    exit 1
  fi
done
gnuplot -e "dir='$tmp/plots'" "$here/scaling.gp"
# Only complete results replace the files in OUT_DIR.
mv -f "$tmp"/plots/scaling_* "$out"/
echo "scaling_plots: wrote $out/scaling_*.png" >&2
