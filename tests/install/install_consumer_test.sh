#!/usr/bin/env bash
# Installs the dsloc build tree into a fresh prefix, then configures, builds and runs a consumer
# project against it with find_package(dsloc): the package config works and every installed
# header compiles without the source tree.
# Usage: install_consumer_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" || { cat "$work/install.log"; exit 1; }
if [ -d "$work/prefix/include/dsloc/core/raycast/internal" ]; then
  echo "internal headers were installed" >&2; exit 1
fi
(cd "$work/prefix/include/dsloc" && find core -name '*.h' | sort | sed 's/.*/#include "&"/') \
  > "$work/all_headers.cc"
if ! grep -q localizer/discrete_status_localizer.h "$work/all_headers.cc"; then
  echo "the localizer's header was not installed" >&2; exit 1
fi
cmake -S "$src/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DDSLOC_ALL_HEADERS_TU="$work/all_headers.cc" \
  > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/consumer/consumer"
