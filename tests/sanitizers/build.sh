#!/usr/bin/env bash
# Configures and builds a sanitizer tree (docs/building.md, "Sanitizers"): clang-14, a Debug build
# (assertions on) at -O1, unity batches, NEEDLESTEER_SANITIZE=KIND:
# - address: AddressSanitizer + UndefinedBehaviorSanitizer, and the libFuzzer targets
#   (NEEDLESTEER_FUZZ: every source is instrumented for libFuzzer's coverage as well);
# - thread: ThreadSanitizer.
# Only the target sanitizer_tests is built: the test programs of that kind (SANITIZE in
# tests/CMakeLists.txt), what they run, and for address the fuzz targets. Incremental: a second
# run rebuilds what changed. Usage: build.sh SOURCE_DIR TREE KIND [JOBS]
# JOBS: compilers at a time, all cores by default (ctest passes 1: a test has one slot).
set -euo pipefail
source_dir=$1
tree=$2
kind=$3
jobs=${4:-$(nproc)}
case "$kind" in
  address) fuzz=ON ;;
  thread) fuzz=OFF ;;
  *)
    echo "build.sh: kind '$kind' unknown: address or thread" >&2
    exit 2
    ;;
esac
mkdir -p "$tree"
if ! cmake -S "$source_dir" -B "$tree" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_UNITY_BUILD=ON \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DNEEDLESTEER_SANITIZE="$kind" -DNEEDLESTEER_FUZZ="$fuzz" -DNEEDLESTEER_BENCH=OFF \
    > "$tree/configure.log" 2>&1; then
  cat "$tree/configure.log"
  exit 1
fi
start=$(date +%s)
cmake --build "$tree" -j "$jobs" --target sanitizer_tests
echo "sanitize: the $kind tree built in $(( $(date +%s) - start )) s"
