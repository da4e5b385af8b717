#pragma once
// Datagrams only from the network interfaces a participant names. Cyclone DDS 0.10 binds every
// socket it receives on to the any-address (ddsi_udp_create_conn: bind_to_any for unicast and
// multicast alike), whatever interfaces its configuration names, and has no setting to change
// that: a datagram that reaches the machine on any interface reaches the participant. A socket
// filter (classic BPF, on the ingress interface's index) drops those that came in elsewhere.
#include <string>
#include <vector>

namespace needlesteer::ipc {

/// The file descriptors of this process's UDP sockets (IPv4 and IPv6), in order.
std::vector<int> udp_sockets();

/// Attaches to each UDP socket of this process that is not in `before` a filter that drops every
/// datagram which came in on an interface not in `interfaces`. The number of sockets so
/// filtered. Throws DdsError naming an interface that does not exist here.
int accept_only_from(const std::vector<std::string>& interfaces, const std::vector<int>& before);

}  // namespace needlesteer::ipc
