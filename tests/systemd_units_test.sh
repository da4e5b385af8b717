#!/usr/bin/env bash
# The installed systemd units pass `systemd-analyze verify` with no warning: install the build to a
# temporary prefix (the units name its needlesteerd), verify both units, fail on any output.
# Usage: systemd_units_test.sh BUILD_DIR
set -euo pipefail
build_dir=$1
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build_dir" --prefix "$prefix" > /dev/null
units=("$prefix/lib/systemd/system/needlesteerd.service" "$prefix/lib/systemd/system/iox-roudi.service")
grep -q "ExecStart=$prefix/bin/needlesteerd" "${units[0]}"
output=$(systemd-analyze verify --man=no "${units[@]}" 2>&1)
if [[ -n "$output" ]]; then
  echo "systemd-analyze verify reported:" >&2
  echo "$output" >&2
  exit 1
fi
echo "systemd units verified: ${units[*]##*/}"
