#!/usr/bin/env bash
# Runs one libFuzzer target of the address tree (tests/sanitizers/build.sh) for a bounded time.
# Usage: run.sh ADDRESS_TREE NAME FUZZ_SOURCE_DIR SECONDS [libFuzzer options...]
# It starts from the seed corpus (FUZZ_SOURCE_DIR/corpus/NAME, read only) and the corpus grown by
# earlier runs (ADDRESS_TREE/corpus/NAME), uses FUZZ_SOURCE_DIR/NAME.dict when there is one, and
# fails on the first crash, sanitizer report, leak, input slower than 10 s or allocation over
# 256 MB, whose input it leaves in ADDRESS_TREE/findings/NAME/ (docs/building.md, "Fuzzing").
set -euo pipefail
build_dir=$1
name=$2
source_dir=$3
seconds=$4
shift 4
binary="$build_dir/tests/fuzz/${name}_fuzz"
corpus="$build_dir/corpus/$name"
findings="$build_dir/findings/$name"
mkdir -p "$corpus" "$findings"
options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=256
         -artifact_prefix="$findings/" -print_final_stats=1 -print_funcs=0)
if [[ -f "$source_dir/$name.dict" ]]; then
  options+=(-dict="$source_dir/$name.dict")
fi
if ! "$binary" "${options[@]}" "$@" "$corpus" "$source_dir/corpus/$name"; then
  echo "fuzz: $name found a problem; its input is in $findings/:" >&2
  ls -l "$findings" >&2
  echo "reproduce: $binary $findings/<file>   (or the g++ build's ${name}_fuzz_replay <file>)" >&2
  exit 1
fi
