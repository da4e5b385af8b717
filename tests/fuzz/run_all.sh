#!/usr/bin/env bash
# `make fuzz`: every libFuzzer target of the address tree for SECONDS each, one after another, each
# on all cores (-fork), from the corpus earlier runs grew. make test runs each for a few seconds
# only (NEEDLESTEER_FUZZ_SECONDS); this is the long run (docs/building.md, "Fuzzing").
# Usage: run_all.sh SOURCE_DIR ADDRESS_TREE SECONDS
set -euo pipefail
source_dir=$1
build_dir=$2
seconds=$3
bash "$source_dir/tests/sanitizers/build.sh" "$source_dir" "$build_dir" address
shopt -s nullglob
targets=("$build_dir"/tests/fuzz/*_fuzz)
if [[ ${#targets[@]} -eq 0 ]]; then
  echo "fuzz: no targets in $build_dir/tests/fuzz" >&2
  exit 1
fi
for binary in "${targets[@]}"; do
  name=$(basename "$binary" _fuzz)
  echo "fuzz: $name for $seconds s"
  bash "$source_dir/tests/fuzz/run.sh" "$build_dir" "$name" "$source_dir/tests/fuzz" "$seconds" \
    -fork="$(nproc)"
done
