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
source "$(dirname "${BASH_SOURCE[0]}")/daemon_helper.sh"
trap 'stop_daemon || true; rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

status_from_peer() {  # status_from_peer DOMAIN: needlectl status from the other end of the link
  ip netns exec "$NEEDLESTEER_PEER_NETNS" env NEEDLESTEER_DDS_INTERFACE=vp \
    "$ctl" --domain "$1" --dds-config "$source/config/dds/ros2.xml" status 2>&1
}

ROS_DOMAIN_ID=23 start_daemon "$daemon" "$work/ros2.log" --set gel.target_nodes=300 \
  --set "daemon.dds_config=\"$source/config/dds/ros2.xml\"" --set 'daemon.dds_interface="vd"' \
  --set 'daemon.dds_domain_variable="ROS_DOMAIN_ID"'
grep -q "DDS domain 23 " "$work/ros2.log" || { cat "$work/ros2.log" >&2; fail "not on ROS_DOMAIN_ID 23"; }
shown=$(status_from_peer 23) || fail "the peer did not find the daemon: $shown"
[[ $shown == "state READY"* ]] || fail "status from the peer: $shown"
stop_daemon || fail "needlesteerd on the ROS 2 profile did not stop cleanly"

start_daemon "$daemon" "$work/loopback.log" --set gel.target_nodes=300 --set daemon.dds_domain=23
if shown=$(status_from_peer 23); then
  fail "the daemon on the loopback profile was found from another interface: $shown"
fi
stop_daemon || fail "needlesteerd on the loopback profile did not stop cleanly"

# An interface this machine does not have is refused, naming the key.
if refused=$("$daemon" --set gel.target_nodes=300 --set 'daemon.dds_interface="eth9x"' 2>&1); then
  fail "needlesteerd started on interface eth9x"
fi
[[ $refused == *'daemon.dds_interface = "eth9x": no such network interface on this machine'* ]] \
  || fail "the refusal: $refused"
echo "the ROS 2 profile: found from the peer on domain 23 by multicast; the loopback profile: not"
