#!/usr/bin/env bash
# Installs the Debian 12 packages dsloc needs to build and test; skips the ones already present.
# Idempotent: a second run installs nothing. Runs apt-get as root (directly, or through sudo).
# Then the independent MCAP reader of the tests: Debian's nodejs and npm when `node` is absent,
# and `npm ci` of tests/tools/mcap_check/package-lock.json (@mcap/core) into its node_modules/.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libbox2d-dev libeigen3-dev libopencv-dev libyaml-cpp-dev libcli11-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libpugixml-dev libpng-dev
  libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libsqlite3-dev parallel
  nlohmann-json3-dev graphviz
  libzstd-dev libceres-dev
  gnuplot-nox
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present" >&2
else
  echo "install_deps: installing ${missing[*]}" >&2
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The MCAP check's node packages, pinned by the committed lock file; skipped when installed from it.
mcap_check="$(cd "$(dirname "$0")/.." && pwd)/tests/tools/mcap_check"
stamp="$mcap_check/node_modules/.dsloc-installed-lock"
if cmp -s "$mcap_check/package-lock.json" "$stamp"; then
  echo "install_deps: $mcap_check/node_modules up to date" >&2
else
  echo "install_deps: npm ci in $mcap_check" >&2
  (cd "$mcap_check" && npm ci --no-audit --no-fund --ignore-scripts)
  cp "$mcap_check/package-lock.json" "$stamp"
fi
