#!/bin/bash
# `make package` (CPack): the two Debian packages are built; needlesteer carries the programs, the
# units (naming /usr/bin/needlesteerd) and the configuration, with the shared libraries it needs
# as dependencies; needlesteer-dev the libraries, headers and CMake package; apt resolves both
# for an install (simulated: nothing on this machine changes); the extracted needlesteerd runs.
# Usage: package_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH)

cpack --config "$build/CPackConfig.cmake" -B "$out" > "$out/cpack.log" 2>&1 || { cat "$out/cpack.log"; fail "cpack"; }
runtime=$(ls "$out"/needlesteer_*_amd64.deb) dev=$(ls "$out"/needlesteer-dev_*_amd64.deb)
depends=$(dpkg-deb -f "$runtime" Depends)
for library in libddsc0debian libcholmod3 libspdlog libtomlplusplus3 libsystemd0; do
  [[ $depends == *"$library"* ]] || fail "needlesteer does not depend on $library: $depends"
done
contents=$(dpkg-deb -c "$runtime")
for file in ./usr/bin/needlesteerd ./usr/bin/needlectl ./usr/bin/needlesteer \
            ./usr/lib/systemd/system/needlesteerd.service ./usr/share/needlesteer/dds/ros2.xml \
            ./usr/share/needlesteer/scenarios/simple.toml \
            ./usr/lib/python3/dist-packages/needlesteer.cpython-311-x86_64-linux-gnu.so; do
  [[ $contents == *" $file"* ]] || fail "needlesteer lacks $file"
done
contents=$(dpkg-deb -c "$dev")
for file in "./usr/lib/$multiarch/cmake/needlesteer/needlesteerConfig.cmake" \
            "./usr/lib/$multiarch/libneedlesteer_ipc.a" ./usr/include/needlesteer/ipc/topics.hpp \
            ./usr/include/needlesteer/needlesteer_msgs.h; do
  [[ $contents == *" $file"* ]] || fail "needlesteer-dev lacks $file"
done
[[ $contents != *" ./usr/lib/lib"* ]] || fail "needlesteer-dev has libraries outside /usr/lib/$multiarch"
dpkg-deb -x "$runtime" "$out/root"
grep -q '^ExecStart=/usr/bin/needlesteerd ' "$out/root/usr/lib/systemd/system/needlesteerd.service" \
  || fail "the packaged unit does not name /usr/bin/needlesteerd"
"$out/root/usr/bin/needlesteerd" --help > /dev/null || fail "the packaged needlesteerd does not run"
apt-get install --simulate -q "$runtime" "$dev" > "$out/apt.log" 2>&1 \
  || { cat "$out/apt.log"; fail "apt cannot install the packages"; }
echo "packages: $(basename "$runtime") ($depends), $(basename "$dev")"
