#!/usr/bin/env bash
# Copies the shared libraries that a build's binaries need (HDF5 and friends) into BUILD/lib, so
# the build folder runs on a GPU machine that has the CUDA driver but none of the Debian packages.
# Binaries find them through an rpath of $ORIGIN/lib (configure with
# -DCMAKE_BUILD_RPATH='$ORIGIN/lib;$ORIGIN/../lib;$ORIGIN/../../lib') or LD_LIBRARY_PATH.
set -euo pipefail
build_dir=${1:?usage: bundle-runtime-libs.sh BUILD_DIR}
rm -rf "$build_dir/lib"
mkdir -p "$build_dir/lib"
find "$build_dir" -maxdepth 3 -type f -perm -u+x ! -path "$build_dir/lib/*" ! -name '*.so*' \
  -exec sh -c 'ldd "$1" 2>/dev/null' _ {} \; \
  | awk '/=>/ {print $3}' | sort -u \
  | grep -vE '/(libc|libm|libpthread|libdl|librt|libgcc_s|libstdc\+\+)\.so|ld-linux' \
  | xargs -r cp -L -t "$build_dir/lib/"
du -sh "$build_dir/lib"
