#!/bin/bash
# `make package` (CPack): the Debian packages are built; needlesteer carries the programs, their
# manual pages, the units (naming /usr/bin/needlesteerd and the installed DAEMON.md), the
# configuration, the Python module and the documentation, with the shared libraries it needs as
# dependencies; needlesteer-dev the libraries (in the multiarch directory), headers and CMake
# package; each its copyright (Apache-2.0) and changelog; the binaries are stripped and their
# symbols and line tables are in needlesteer-dbgsym, found by build ID; the static libraries have
# no debugging information. lintian reports no error and no warning on the three packages;
# each manual page renders without a warning and documents every subcommand its --help lists;
# apt resolves the packages for an install (simulated: nothing on this machine changes); the
# extracted needlesteerd runs.
# Usage: package_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH)

cpack --config "$build/CPackConfig.cmake" -B "$out" > "$out/cpack.log" 2>&1 || { cat "$out/cpack.log"; fail "cpack"; }
runtime=$(ls "$out"/needlesteer_*_amd64.deb) dev=$(ls "$out"/needlesteer-dev_*_amd64.deb)
dbgsym=$(ls "$out"/needlesteer-dbgsym_*_amd64.deb)
version=$(dpkg-deb -f "$runtime" Version)
depends=$(dpkg-deb -f "$runtime" Depends)
for library in libddsc0debian libcholmod3 libspdlog libtomlplusplus3 libsystemd0; do
  [[ $depends == *"$library"* ]] || fail "needlesteer does not depend on $library: $depends"
done
programs=(usr/bin/needlesteerd usr/bin/needlectl usr/bin/needlesteer)
module=usr/lib/python3/dist-packages/needlesteer.cpython-311-x86_64-linux-gnu.so
contents=$(dpkg-deb -c "$runtime")
for file in "${programs[@]}" "$module" usr/lib/systemd/system/needlesteerd.service \
            usr/share/needlesteer/dds/ros2.xml usr/share/needlesteer/scenarios/simple.toml \
            usr/share/man/man8/needlesteerd.8.gz usr/share/man/man1/needlectl.1.gz \
            usr/share/man/man1/needlesteer.1.gz usr/share/doc/needlesteer/DAEMON.md \
            usr/share/doc/needlesteer/copyright usr/share/doc/needlesteer/changelog.gz; do
  [[ $contents == *" ./$file"* ]] || fail "needlesteer lacks /$file"
done
contents=$(dpkg-deb -c "$dev")
for file in "usr/lib/$multiarch/cmake/needlesteer/needlesteerConfig.cmake" \
            "usr/lib/$multiarch/libneedlesteer_ipc.a" usr/include/needlesteer/ipc/topics.hpp \
            usr/include/needlesteer/needlesteer_msgs.h usr/share/doc/needlesteer-dev/copyright \
            usr/share/doc/needlesteer-dev/changelog.gz; do
  [[ $contents == *" ./$file"* ]] || fail "needlesteer-dev lacks /$file"
done
[[ $contents != *" ./usr/lib/lib"* ]] || fail "needlesteer-dev has libraries outside /usr/lib/$multiarch"

dpkg-deb -x "$runtime" "$out/root"
dpkg-deb -x "$dev" "$out/root-dev"
dpkg-deb -x "$dbgsym" "$out/dbgsym"
doc=$out/root/usr/share/doc/needlesteer
grep -qx 'License: Apache-2.0' "$doc/copyright" || fail "the copyright does not state Apache-2.0"
cmp -s "$doc/copyright" "$out/root-dev/usr/share/doc/needlesteer-dev/copyright" \
  || fail "the two packages' copyright files differ"
[[ $(zcat "$doc/changelog.gz" | head -1) == "needlesteer ($version) "* ]] \
  || fail "the changelog's latest entry is not $version: $(zcat "$doc/changelog.gz" | head -1)"
# The ROS 2 package.xml (installed with the IDL) names the packages' maintainer.
maintainer=$(dpkg-deb -f "$runtime" Maintainer)
ros_maintainer=$(python3 -c 'import sys, xml.etree.ElementTree as E
m = E.parse(sys.argv[1]).getroot().find("maintainer"); print(m.text, "<" + m.get("email") + ">")' \
  "$out/root/usr/share/needlesteer/ros2/needlesteer_msgs/package.xml")
[[ $maintainer == "$ros_maintainer" ]] || fail "Maintainer: $maintainer, package.xml: $ros_maintainer"

# Stripped, each with its symbols and line tables in needlesteer-dbgsym under its build ID.
for binary in "${programs[@]}" "$module"; do
  [[ $(file -b "$out/root/$binary") == *", stripped" ]] || fail "/$binary is not stripped"
  id=$(readelf --notes "$out/root/$binary" | sed -n 's/.*Build ID: //p')
  debug=$out/dbgsym/usr/lib/debug/.build-id/${id:0:2}/${id:2}.debug
  [[ -f $debug ]] || fail "needlesteer-dbgsym has no symbols of /$binary (build ID $id)"
  symbols=$(nm "$debug")
  [[ $(wc -l <<< "$symbols") -gt 1000 ]] || fail "$debug: $(wc -l <<< "$symbols") symbols"
  [[ $binary == "$module" || $symbols == *" T main"$'\n'* ]] || fail "$debug: no main"
  [[ $(readelf --sections "$debug") == *" .debug_line "* ]] || fail "$debug: no line table"
done
for library in "$out/root-dev/usr/lib/$multiarch/"*.a; do
  [[ $(readelf --sections "$library") != *" .debug_"* ]] || fail "$library has debugging information"
done

grep -q '^ExecStart=/usr/bin/needlesteerd ' "$out/root/usr/lib/systemd/system/needlesteerd.service" \
  || fail "the packaged unit does not name /usr/bin/needlesteerd"
grep -qx 'Documentation=man:needlesteerd(8) file:/usr/share/doc/needlesteer/DAEMON.md' \
  "$out/root/usr/lib/systemd/system/needlesteerd.service" \
  || fail "the packaged unit's Documentation= is not its manual page and DAEMON.md"
"$out/root/usr/bin/needlesteerd" --help > /dev/null || fail "the packaged needlesteerd does not run"

# Each manual page renders without a warning (what lintian runs) and has its sections; every
# subcommand in a program's --help has its subsection.
for page in man8/needlesteerd.8 man1/needlectl.1 man1/needlesteer.1; do
  program=$(basename "${page%.*}")
  file=$out/root/usr/share/man/$page.gz
  warnings=$(MANWIDTH=80 man --warnings -E UTF-8 -l -Tutf8 -Z "$file" 2>&1 > /dev/null)
  [[ -z $warnings ]] || fail "$page: $warnings"
  text=$(MANWIDTH=80 man -l "$file" 2>/dev/null)
  for heading in NAME SYNOPSIS DESCRIPTION OPTIONS "SEE ALSO"; do
    grep -qx "$heading" <<< "$text" || fail "$page has no $heading"
  done
  grep -qE "^ +$program - \S" <<< "$text" || fail "$page: no NAME line '$program - ...'"
  mapfile -t subcommands < <("$out/root/usr/bin/$program" --help \
                              | sed -n '/^Subcommands:$/,/^$/s/^  \([a-z-]*\) .*/\1/p')
  for subcommand in "${subcommands[@]}"; do
    grep -qE "^ +$program $subcommand( |$)" <<< "$text" || fail "$page lacks subcommand $subcommand"
  done
done
grep -qE "^ +needlectl insert" <<< "$(MANWIDTH=80 man -l "$out/root/usr/share/man/man1/needlectl.1.gz")" \
  || fail "needlectl.1 does not document needlectl insert"

# lintian, Debian's profile: no error, no warning, and no override in the packages.
if ! lintian --fail-on error,warning,override --tag-display-limit 0 "$runtime" "$dev" "$dbgsym" \
     > "$out/lintian.log" 2>&1; then
  cat "$out/lintian.log"
  fail "lintian"
fi
apt-get install --simulate -q "$runtime" "$dev" "$dbgsym" > "$out/apt.log" 2>&1 \
  || { cat "$out/apt.log"; fail "apt cannot install the packages"; }
echo "packages: $(basename "$runtime") ($depends), $(basename "$dev"), $(basename "$dbgsym");" \
     "lintian: no error, no warning"
