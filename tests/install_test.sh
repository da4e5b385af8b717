#!/bin/bash
# `cmake --install` into a staging root: a program built against it with find_package(needlesteer)
# (in lib/<multiarch>/cmake) runs; no installed text file or manual page names the build or source
# tree; the installed needlesteerd runs from there (started from /, on a domain of its own) and the
# installed needlectl reads its status; the installed unit names the installed program and
# documentation.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd) source=$(cd "$2" && pwd)
stage=$(mktemp -d)
source "$(dirname "${BASH_SOURCE[0]}")/daemon_helper.sh"
trap 'stop_daemon || true; rm -rf "$stage"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH)

cmake --install "$build" --prefix "$stage/usr" > "$stage/install.log" || { cat "$stage/install.log"; fail "cmake --install"; }
for file in bin/needlesteerd bin/needlectl bin/needlesteer \
            "lib/$multiarch/cmake/needlesteer/needlesteerConfig.cmake" \
            "lib/$multiarch/libneedlesteer_config.a" include/needlesteer/config/scenario_loader.hpp \
            include/needlesteer/needlesteer_msgs.h include/needlesteer/builtin_interfaces/msg/Time_.h \
            lib/systemd/system/needlesteerd.service \
            share/needlesteer/dds/ros2.xml share/needlesteer/scenarios/simple.toml \
            share/needlesteer/ros2/needlesteer_msgs/msg/Status.msg share/man/man8/needlesteerd.8.gz \
            share/man/man1/needlectl.1.gz share/man/man1/needlesteer.1.gz \
            share/doc/needlesteer/DAEMON.md; do
  [[ -e $stage/usr/$file ]] || fail "not installed: $file"
done
if leaks=$(grep -rIl -e "$build" -e "$source" "$stage/usr"); then
  fail "installed files name the build or source tree: $leaks"
fi
if leaks=$(zgrep -l -e "$build" -e "$source" "$stage"/usr/share/man/man*/*.gz); then
  fail "manual pages name the build or source tree: $leaks"
fi
unit=$stage/usr/lib/systemd/system/needlesteerd.service
grep -q "^ExecStart=$stage/usr/bin/needlesteerd " "$unit" \
  || fail "the unit does not name the installed needlesteerd"
grep -qx "Documentation=man:needlesteerd(8) file:$stage/usr/share/doc/needlesteer/DAEMON.md" "$unit" \
  || fail "the unit does not name the installed DAEMON.md"

cmake -S "$source/tests/install_consumer" -B "$stage/consumer" -DCMAKE_PREFIX_PATH="$stage/usr" \
  > "$stage/consumer.log" 2>&1 && cmake --build "$stage/consumer" >> "$stage/consumer.log" 2>&1 \
  || { cat "$stage/consumer.log"; fail "the consumer of find_package(needlesteer) did not build"; }
shown=$("$stage/consumer/consumer")
[[ $shown == "gel nodes 600, 6 waypoints; topic needlesteer/status of type needlesteer_msgs::msg::dds_::Status_" ]] \
  || fail "the consumer printed: $shown"

# Domains 40 to 79: apart from the C++ tests' (100 to 199, tests/dds_test_domain.hpp) and the Fast
# DDS ones' (200 to 231), which ctest runs beside this one.
domain=$((40 + $$ % 40))
cd /
start_daemon "$stage/usr/bin/needlesteerd" "$stage/daemon.log" --set gel.target_nodes=300 \
  --set daemon.dds_domain=$domain
status=$("$stage/usr/bin/needlectl" --domain $domain status) || fail "installed needlectl: $status"
[[ $status == "state READY"* ]] || fail "the installed daemon's status: $status"
stop_daemon || { cat "$stage/daemon.log"; fail "the installed needlesteerd did not stop cleanly"; }
echo "installed into a staging root: the consumer printed \"$shown\"; needlesteerd READY"
