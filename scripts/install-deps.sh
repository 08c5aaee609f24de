#!/usr/bin/env bash
# Installs eglider's build and test dependencies from Debian 12 packages.
# Idempotent: does nothing when every package is already present.
set -euo pipefail

packages=(
  build-essential cmake make pkg-config
  libeigen3-dev
  libhdf5-dev hdf5-tools
  catch2
  librandom123-dev
  libtomlplusplus-dev
  libcli11-dev
  nlohmann-json3-dev
  libfmt-dev
  libpng-dev zlib1g-dev libxml2-utils  # zlib: also the parallel compression of results
  libboost-dev
  openmpi-bin libopenmpi-dev  # MPI campaigns over ranks and nodes (docs/scaling.md)
  clang-14 libfuzzer-14-dev  # the fuzz targets' smoke run in `make test` (docs/fuzzing.md)
)
# --browser: also Debian's chromium, for the real-browser test of the HTML report
# (scripts/browser-check.sh runs this when chromium is missing).
if [ "${1:-}" = "--browser" ]; then
  packages+=(chromium)
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
