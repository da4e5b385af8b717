#!/usr/bin/env bash
# Configures and builds the fuzz build (NEEDLESTEER_FUZZ=ON: clang, libFuzzer, ASan + UBSan; only
# the fuzz targets and the libraries they link) in BUILD_DIR. Incremental: a second run rebuilds
# what changed. Usage: build.sh SOURCE_DIR BUILD_DIR [JOBS]   (docs/building.md, "Fuzzing")
# JOBS: compilers at a time, all cores by default (ctest passes 1: a test has one slot).
set -euo pipefail
source_dir=$1
build_dir=$2
jobs=${3:-$(nproc)}
mkdir -p "$build_dir"
# Debug: assertions (Eigen's index checks among them) stay on; cmake/Fuzz.cmake adds -O1.
if ! cmake -S "$source_dir" -B "$build_dir" -DNEEDLESTEER_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_UNITY_BUILD=ON \
    > "$build_dir/configure.log" 2>&1; then
  cat "$build_dir/configure.log"
  exit 1
fi
start=$(date +%s)
cmake --build "$build_dir" -j "$jobs"
echo "fuzz build: $(( $(date +%s) - start )) s"
