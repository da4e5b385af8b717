#!/bin/bash
# Runs a command in a network namespace of its own, linked to a second one (the "peer", another
# machine on the link) by a veth pair: here vd 10.231.0.1/24, there vp 10.231.0.2/24; loopback up
# in both, with multicast on it here (a route for 224.0.0.0/4), so that multicast discovery stays
# inside. The peer's name is in NEEDLESTEER_PEER_NETNS. Nothing leaves this machine. Root only:
# exits 77 (ctest's skip) otherwise. Usage: in_netns.sh COMMAND [ARGUMENTS...]
set -euo pipefail
if [[ $(id -u) -ne 0 && " $* " == *" --list-"* ]]; then
  exec "$@"  # ctest's discovery of a Catch2 executable's cases needs no namespace
fi
if [[ $(id -u) -ne 0 ]]; then
  echo "in_netns.sh: needs root to make network namespaces: skipped" >&2
  exit 77
fi
here="needlesteer-$$"
peer="needlesteer-peer-$$"
ip netns add "$here"
ip netns add "$peer"
trap 'ip netns del "$here"; ip netns del "$peer"' EXIT
ip link add vd netns "$here" type veth peer name vp netns "$peer"
ip -n "$here" addr add 10.231.0.1/24 dev vd
ip -n "$peer" addr add 10.231.0.2/24 dev vp
for ns in "$here" "$peer"; do
  ip -n "$ns" link set lo up
done
ip -n "$here" link set vd up
ip -n "$peer" link set vp up
ip -n "$here" link set lo multicast on
ip -n "$here" route add 224.0.0.0/4 dev lo
NEEDLESTEER_PEER_NETNS="$peer" ip netns exec "$here" "$@"
