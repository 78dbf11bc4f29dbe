#!/usr/bin/env bash
# A small sweep split into K shards run by GNU parallel, merged, equals the single-process run row
# for row (everything but wall time); a sweep killed with kill -9 resumes to the same rows.
# Usage: sweep_parallel_test.sh DSLOC SOURCE_DIR WORK_DIR. Exit 77 (skip) without GNU parallel.
set -euo pipefail
dsloc=$1 src=$2 work=$3
command -v parallel >/dev/null || { echo "GNU parallel is not installed (tools/install_deps.sh)"; exit 77; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cat > tiny.yaml <<YAML
world: $src/sim/worlds/exhibition_hall.yaml
robot: $src/robots/jinny.yaml
start: [5.0, 18.0, 90]
duration: 3
motion:
  segments: [{duration: 3, vx: 0.3}]
localization:
  initial_pose: known
  samples: {global: 200, local: 100}
pedestrians:
  walkers:
    - {start: [4.0, 20.5], radius: 0.3, speed: 0.8, route: [[4.0, 25]]}
    - {start: [6.0, 20.5], radius: 0.3, speed: 0.8, route: [[6.0, 25]]}
expect:
  pose_error: {final_below: 0.3}
YAML
cat > spec.yaml <<YAML
scenarios: [tiny.yaml]
grid:
  thresholds.reliability_percent: [40, 60]
  laser.noise_sd: [0.01, 0.05]
seeds: [3, 1, 2]
YAML
K=4
"$dsloc" sweep run spec.yaml --out single.sqlite -q
parallel --halt now,fail=1 -j 2 "$dsloc" sweep run spec.yaml --out shard{}.sqlite -q --shard {}/$K \
  ::: $(seq 0 $((K - 1)))
"$dsloc" sweep merge $(for i in $(seq 0 $((K - 1))); do echo shard$i.sqlite; done) -o merged.sqlite
"$dsloc" sweep rows single.sqlite > single.txt
"$dsloc" sweep rows merged.sqlite > merged.txt
[ "$(grep -vc '^#' single.txt)" -eq 12 ] || { echo "expected 12 rows"; cat single.txt; exit 1; }
diff single.txt merged.txt || { echo "merged shards differ from the single run"; exit 1; }

# kill -9 in the middle, then resume: same rows, none lost or duplicated.
"$dsloc" sweep run spec.yaml --out killed.sqlite -q --jobs 2 &
pid=$!
for _ in $(seq 1 200); do
  n=$("$dsloc" sweep rows killed.sqlite 2>/dev/null | grep -vc '^#' || true)
  [ "${n:-0}" -ge 2 ] && break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
before=$("$dsloc" sweep rows killed.sqlite | grep -vc '^#' || true)
echo "killed after $before rows"
"$dsloc" sweep run spec.yaml --out killed.sqlite 2> resume.err
grep -q "already in killed.sqlite" resume.err
"$dsloc" sweep rows killed.sqlite > killed.txt
diff single.txt killed.txt || { echo "resumed sweep differs from the single run"; exit 1; }
echo "sweep_parallel_test: $K shards via GNU parallel == single run; kill -9 + resume == single run"
