#!/usr/bin/env bash
# Installs the dsloc build tree into a fresh prefix, then configures, builds and runs a consumer
# project against it with find_package(dsloc): the package config and public headers are usable.
# Usage: install_consumer_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
if [ -d "$work/prefix/include/dsloc/core/raycast/internal" ]; then
  echo "internal headers were installed" >&2; exit 1
fi
cmake -S "$src/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
"$work/consumer/consumer"
