#!/usr/bin/env bash
# Runs one test program of a sanitizer tree (tests/sanitizers/build.sh) and fails on any
# sanitizer report, its own or its child processes' (the e2e tests run needlesteerd, needlectl and
# the plant; their reports would otherwise go to a log the test deletes). Each process writes its
# reports to TREE/reports/PROGRAM/<sanitizer>.<pid>; they are printed here.
# Usage: run.sh TREE KIND PROGRAM [test program arguments...]   (docs/building.md, "Sanitizers")
set -euo pipefail
tree=$1
kind=$2
program=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
reports="$tree/reports/$program"
rm -rf "$reports"
mkdir -p "$reports"
case "$kind" in
  address)
    # Every error stops the process (ASan's default; -fno-sanitize-recover=all for UBSan).
    export ASAN_OPTIONS="log_path=$reports/asan:detect_leaks=1:strict_string_checks=1"
    export UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:halt_on_error=1"
    ;;
  thread)
    # Every report is kept (not only the first), and the process exits 66 after any.
    export TSAN_OPTIONS="log_path=$reports/tsan:suppressions=$here/tsan.supp:second_deadlock_stack=1:halt_on_error=0"
    # OpenBLAS's idle pool threads call sched_yield for about 0.1 s before they sleep; each call
    # through TSan's interceptor is slow, and the safety tests spent half their CPU time in the
    # kernel (133 of 268 s). 2^4 cycles: they sleep at once (23 of 146 s, the same wall time).
    export OPENBLAS_THREAD_TIMEOUT=4
    ;;
  *)
    echo "run.sh: kind '$kind' unknown: address or thread" >&2
    exit 2
    ;;
esac
status=0
"$tree/tests/$program" "$@" || status=$?
shopt -s nullglob
found=("$reports"/*)
if [[ ${#found[@]} -gt 0 ]]; then
  for report in "${found[@]}"; do
    echo "=== $report"
    cat "$report"
  done
  echo "sanitize: $kind: ${#found[@]} report files from $program (above), in $reports" >&2
  exit 1
fi
exit "$status"
