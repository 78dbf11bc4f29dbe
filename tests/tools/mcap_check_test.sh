#!/usr/bin/env bash
# The MCAP files of `dsloc run`, `dsloc run --mcap-compression none` and `dsloc sim` read by the
# official @mcap/core package (tests/tools/mcap_check/check_mcap.js): every record, the CRCs,
# every message against its schema and Foxglove's published one. Exit 77 (skip) without node or
# the packages: tools/install_deps.sh installs both.
# Usage: mcap_check_test.sh DSLOC SOURCE_DIR WORK_DIR
set -uo pipefail
dsloc=$1 src=$2 work=$3
checker=$src/tests/tools/mcap_check/check_mcap.js
if ! command -v node >/dev/null 2>&1; then
  echo "SKIP: node is not installed; tools/install_deps.sh installs it" >&2
  exit 77
fi
if [ ! -d "$src/tests/tools/mcap_check/node_modules/@mcap/core" ]; then
  echo "SKIP: @mcap/core is not installed; tools/install_deps.sh runs npm ci in tests/tools/mcap_check" >&2
  exit 77
fi
rm -rf "$work" && mkdir -p "$work" || exit 2
cat >"$work/short.yaml" <<YAML
world: $src/sim/worlds/exhibition_hall.yaml
robot: $src/robots/jinny.yaml
start: [5.0, 18.0, 90]
duration: 4
motion:
  segments: [{duration: 4}]
localization:
  initial_pose: known
pedestrians:
  walkers:
    - {start: [4.0, 22.0], route: [[4.0, 19.5]], speed: 1.0}
YAML
"$dsloc" run "$work/short.yaml" --mcap "$work/run.mcap" >/dev/null || exit 1
"$dsloc" run "$work/short.yaml" --mcap "$work/none.mcap" --mcap-compression none >/dev/null || exit 1
"$dsloc" sim "$src/scenarios/examples/hall_walk.yaml" --duration 3 --mcap "$work/sim.mcap" >/dev/null ||
  exit 1
fail=0
for f in run none sim; do
  node "$checker" "$work/$f.mcap" || fail=1
done
# Every channel of a closed-loop run is there.
out=$(node "$checker" "$work/run.mcap")
for topic in /map /scan /pose/true /pose/odometry /pose/published /samples /tf /pedestrians \
             /localizer/status /petri/firings; do
  if ! grep -qE "^  $topic +" <<<"$out"; then echo "FAIL: no channel $topic" >&2; fail=1; fi
done
# A corrupted file is refused (the checker is not a rubber stamp).
cp "$work/none.mcap" "$work/bad.mcap"
printf 'X' | dd of="$work/bad.mcap" bs=1 seek=4000 conv=notrunc status=none
if node "$checker" "$work/bad.mcap" >/dev/null 2>&1; then
  echo "FAIL: a corrupted file passed the check" >&2
  fail=1
fi
exit $fail
