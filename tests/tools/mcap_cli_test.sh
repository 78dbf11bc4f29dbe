#!/usr/bin/env bash
# dsloc run/sim --mcap: two runs of the same scenario give byte-identical files, another seed a
# different one; bad flags and unwritable paths exit 2 and leave no file.
# Usage: mcap_cli_test.sh DSLOC SOURCE_DIR WORK_DIR
set -uo pipefail
dsloc=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 2
# A 4 s closed-loop scenario: Jinny standing in the hall, one visitor walking up.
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
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1" >&2; fail=1; else echo "ok: $1"; fi; }
"$dsloc" run "$work/short.yaml" --mcap "$work/a.mcap" >/dev/null
check "dsloc run --mcap exits 0" '[ $? -eq 0 ]'
"$dsloc" run "$work/short.yaml" --mcap "$work/b.mcap" >/dev/null
check "same scenario and seed: byte-identical MCAP" 'cmp "$work/a.mcap" "$work/b.mcap"'
"$dsloc" run "$work/short.yaml" --seed 9 --mcap "$work/c.mcap" >/dev/null
check "another seed: a different MCAP" '! cmp -s "$work/a.mcap" "$work/c.mcap"'
"$dsloc" sim "$src/scenarios/examples/hall_walk.yaml" --duration 3 --mcap "$work/s1.mcap" >/dev/null
"$dsloc" sim "$src/scenarios/examples/hall_walk.yaml" --duration 3 --mcap "$work/s2.mcap" >/dev/null
check "dsloc sim --mcap: byte-identical twice" 'cmp "$work/s1.mcap" "$work/s2.mcap"'
"$dsloc" run "$work/short.yaml" --seeds 1-2 --mcap "$work/x.mcap" >/dev/null 2>"$work/err1"
check "--mcap with --seeds: exit 2" '[ $? -eq 2 ] && grep -q -- "--mcap: not with --seeds" "$work/err1"'
"$dsloc" run "$work/short.yaml" --mcap "$work/x.mcap" --mcap-compression lz4 >/dev/null 2>&1
check "--mcap-compression lz4: exit 2" '[ $? -eq 2 ]'
"$dsloc" run "$work/short.yaml" --mcap "$work/no/such/dir/x.mcap" >/dev/null 2>"$work/err2"
check "unwritable --mcap: exit 2 naming the file" '[ $? -eq 2 ] && grep -q "no/such/dir/x.mcap" "$work/err2"'
cp "$work/short.yaml" "$work/keep.yaml"
"$dsloc" sim "$work/keep.yaml" --mcap "$work/keep.yaml" >/dev/null 2>"$work/err3"
check "--mcap onto the scenario: exit 2, scenario kept" '[ $? -eq 2 ] && cmp -s "$work/short.yaml" "$work/keep.yaml" && grep -q "is the input" "$work/err3"'
check "no file left after the failures" '[ ! -e "$work/x.mcap" ] && [ -z "$(ls -A "$work" | grep tmp-dsloc)" ]'
exit $fail
