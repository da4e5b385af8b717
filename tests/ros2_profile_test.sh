#!/bin/bash
# needlesteerd on the ROS 2 profile (config/dds/ros2.xml on interface vd, the domain from
# ROS_DOMAIN_ID), run by tests/in_netns.sh: a client at the link's other end (the peer namespace,
# interface vp, the same profile) finds it by multicast discovery and reads its status; the
# daemon on its default, loopback, profile is not found from there; an interface that does not
# exist is refused.
# Usage: in_netns.sh ros2_profile_test.sh NEEDLESTEERD NEEDLECTL SOURCE_DIR
set -euo pipefail
daemon=$1 ctl=$2 source=$3
work=$(mktemp -d)
pid=""
trap '[[ -n $pid ]] && kill "$pid" 2>/dev/null; wait 2>/dev/null; rm -rf "$work"' EXIT

start_daemon() {  # start_daemon LOG [--set KEY=VALUE ...]
  local log=$1
  shift
  "$daemon" --set gel.target_nodes=300 "$@" >"$log" 2>&1 &
  pid=$!
  for _ in $(seq 600); do
    grep -q "needlesteerd ready" "$log" && return 0
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  echo "FAILED: needlesteerd did not start:" >&2
  cat "$log" >&2
  exit 1
}

status_from_peer() {  # status_from_peer DOMAIN: needlectl status from the other end of the link
  ip netns exec "$NEEDLESTEER_PEER_NETNS" env NEEDLESTEER_DDS_INTERFACE=vp \
    "$ctl" --domain "$1" --dds-config "$source/config/dds/ros2.xml" status 2>&1
}

ROS_DOMAIN_ID=23 start_daemon "$work/ros2.log" --set "daemon.dds_config=\"$source/config/dds/ros2.xml\"" \
  --set 'daemon.dds_interface="vd"' --set 'daemon.dds_domain_variable="ROS_DOMAIN_ID"'
grep -q "DDS domain 23 " "$work/ros2.log" || { echo "FAILED: not on ROS_DOMAIN_ID 23:" >&2; cat "$work/ros2.log" >&2; exit 1; }
shown=$(status_from_peer 23) || { echo "FAILED: the peer did not find the daemon: $shown" >&2; exit 1; }
[[ $shown == "state READY"* ]] || { echo "FAILED: status from the peer: $shown" >&2; exit 1; }
kill "$pid"
wait "$pid" || true

start_daemon "$work/loopback.log" --set daemon.dds_domain=23
if shown=$(status_from_peer 23); then
  echo "FAILED: the daemon on the loopback profile was found from another interface: $shown" >&2
  exit 1
fi
kill "$pid"
wait "$pid" || true
pid=""

# An interface this machine does not have is refused, naming the key.
if refused=$("$daemon" --set gel.target_nodes=300 --set 'daemon.dds_interface="eth9x"' 2>&1); then
  echo "FAILED: needlesteerd started on interface eth9x" >&2
  exit 1
fi
[[ $refused == *'daemon.dds_interface = "eth9x": no such network interface on this machine'* ]] \
  || { echo "FAILED: the refusal: $refused" >&2; exit 1; }
echo "the ROS 2 profile: found from the peer on domain 23 by multicast; the loopback profile: not"
