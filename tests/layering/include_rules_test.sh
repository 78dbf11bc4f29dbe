#!/usr/bin/env bash
# The layering rules as include checks over the source tree: core's algorithms never see Box2D,
# GL, YAML or a clock (formats live in core/io), core never includes a higher layer, sim never
# sees GL outside sim/render, benchmarks never include tests/, and no installed core header
# includes a core/**/internal/ header; no test or benchmark compiles tools/*.cc.
# Usage: include_rules_test.sh SOURCE_DIR
set -uo pipefail
cd "$1" || exit 2
fail=0
# check NAME FILES_FIND_ARGS... -- PATTERN: every match of PATTERN in those files is a violation.
check() {
  local name=$1 pattern=$2; shift 2
  local hits
  hits=$(find "$@" \( -name '*.h' -o -name '*.cc' \) -print0 2>/dev/null |
         xargs -0 grep -nE "$pattern" 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "layering: $name" >&2
    echo "$hits" >&2
    fail=1
  fi
}
core_algorithms=(core -path core/io -prune -o)
check "core (outside core/io) includes Box2D, GL, yaml-cpp or a clock" \
  '#include <(box2d|GL/|yaml-cpp|chrono>|ctime>)' "${core_algorithms[@]}" -type f
check "core includes a higher layer (robots, sim, scenarios, tools, tests)" \
  '#include "(robots|sim|scenarios|tools|tests)/' core
check "sim (outside sim/render) includes GL or OSMesa" \
  '#include <(GL/|osmesa)' sim -path sim/render -prune -o -type f
check "sim includes scenarios or tools" '#include "(scenarios|tools)/' sim
check "benchmarks include tests/" '#include "tests/' tools/bench
check "a public core header includes an internal/ header" \
  '#include "core/[a-z_]+/internal/' core -path '*/internal' -prune -o -type f -name '*.h'
cmake_hits=$(grep -rnE 'tools/[a-z_]+\.cc' tests tools/bench --include=CMakeLists.txt)
if [ -n "$cmake_hits" ]; then
  echo "layering: a test or benchmark compiles a tools/*.cc file" >&2
  echo "$cmake_hits" >&2
  fail=1
fi
if [ "$fail" -eq 0 ]; then echo "layering: all include rules hold"; fi
exit "$fail"
