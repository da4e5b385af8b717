#!/usr/bin/env bash
# run.sh's own test: in a scratch tree, a program with a data race (TSan), one with a heap
# overflow (ASan) and one that overflows a signed int (UBSan) are each a failure with the report
# printed, also when the error is in a child process whose exit status nobody checks; a clean
# program passes. Usage: run_test.sh SCRATCH_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
scratch=$1
rm -rf "$scratch"
mkdir -p "$scratch/tests"
cat > "$scratch/race.cpp" <<'CPP'
#include <thread>
int shared = 0;
int main() {
  std::thread other([] { shared = 1; });
  shared = 2;
  other.join();
  return 0;
}
CPP
cat > "$scratch/overflow.cpp" <<'CPP'
#include <cstdlib>
int main(int argc, char**) {
  int* a = static_cast<int*>(std::malloc(4 * sizeof(int)));
  a[argc + 3] = 1;
  std::free(a);
  return 0;
}
CPP
cat > "$scratch/signed.cpp" <<'CPP'
#include <climits>
int main(int argc, char**) { return (INT_MAX - 1 + argc + argc) > 0 ? 0 : 1; }
CPP
cat > "$scratch/parent.sh" <<'SH'
#!/usr/bin/env bash
"$(dirname "$0")/race" || true   # a child whose status is ignored
exit 0
SH
cat > "$scratch/clean.cpp" <<'CPP'
int main() { return 0; }
CPP
clang++-14 -g -fsanitize=thread "$scratch/race.cpp" -o "$scratch/tests/race"
clang++-14 -g -fsanitize=address,undefined "$scratch/overflow.cpp" -o "$scratch/tests/overflow"
clang++-14 -g -fsanitize=address,undefined -fno-sanitize-recover=all "$scratch/signed.cpp" \
  -o "$scratch/tests/signed"
clang++-14 -g -fsanitize=address,undefined "$scratch/clean.cpp" -o "$scratch/tests/clean"
cp "$scratch/parent.sh" "$scratch/tests/parent"
chmod +x "$scratch/tests/parent"

# expect_failure KIND PROGRAM TEXT: run.sh fails, and prints TEXT from the report.
expect_failure() {
  local out status=0
  out=$(bash "$here/run.sh" "$scratch" "$1" "$2" 2>&1) || status=$?
  if [[ $status -eq 0 || "$out" != *"$3"* ]]; then
    echo "run.sh $1 $2: exit $status, wanted a failure naming '$3'; it printed:"
    echo "$out"
    exit 1
  fi
  echo "run.sh $1 $2: failed as it should (exit $status), the report printed"
}
expect_failure thread race "ThreadSanitizer: data race"
expect_failure thread parent "ThreadSanitizer: data race"
expect_failure address overflow "AddressSanitizer: heap-buffer-overflow"
expect_failure address signed "runtime error: signed integer overflow"
bash "$here/run.sh" "$scratch" address clean
echo "run.sh address clean: passed"
