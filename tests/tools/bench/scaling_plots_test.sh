#!/usr/bin/env bash
# tools/bench/scaling_plots.sh --quick writes the four plots as PNG and their data (every
# benchmark size a row), and a missing build is an error (exit 2). Speed is not checked here.
# Usage: scaling_plots_test.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$1 build=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
bash "$src/tools/bench/scaling_plots.sh" --quick "$build" "$work/out" 2>"$work/log"
expect_rows() {  # FILE ROWS
  local n
  n=$(wc -l <"$1")
  [ "$n" -eq "$2" ] || { echo "FAIL: $1 has $n rows, expected $2"; cat "$1"; exit 1; }
}
expect_rows "$work/out/scaling_update_samples.dat" 7
expect_rows "$work/out/scaling_update_beams.dat" 7
expect_rows "$work/out/scaling_sim_walkers.dat" 7
expect_rows "$work/out/scaling_cast_map_size.dat" 10
for f in update_samples update_beams sim_walkers cast_map_size; do
  png="$work/out/scaling_$f.png"
  [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] ||
    { echo "FAIL: $png is not a PNG"; exit 1; }
done
# Rows are sorted by size: samples 100 ... 100000, walkers 0 ... 500.
[ "$(head -1 "$work/out/scaling_update_samples.dat" | cut -d' ' -f1)" = 100 ] || { echo "FAIL: order"; exit 1; }
[ "$(tail -1 "$work/out/scaling_sim_walkers.dat" | cut -d' ' -f1)" = 500 ] || { echo "FAIL: order"; exit 1; }
set +e
bash "$src/tools/bench/scaling_plots.sh" --quick "$work/no-build" "$work/out2" 2>"$work/err"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "FAIL: missing build gave exit $rc"; exit 1; }
grep -q "not found (build" "$work/err" || { echo "FAIL: message"; cat "$work/err"; exit 1; }
echo "scaling plots: 4 PNG, 31 rows"
