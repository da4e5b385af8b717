// ipc/interface_filter: a UDP socket bound to the any-address, as Cyclone DDS binds, takes
// datagrams only from the interfaces it is filtered to. Run in a network namespace of its own
// (tests/in_netns.sh): a datagram from the peer namespace comes in on vd, one from here on lo.
#include "ipc/interface_filter.hpp"

#include <arpa/inet.h>
#include <linux/filter.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include "ipc/dds_error.hpp"
#include "ipc/participant.hpp"

using namespace needlesteer;

namespace {

// A UDP socket bound to 0.0.0.0 on a port of the kernel's choice.
struct AnyAddressSocket {
  AnyAddressSocket() : fd(socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_ANY);
    REQUIRE(bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
    socklen_t size = sizeof address;
    REQUIRE(getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) == 0);
    port = ntohs(address.sin_port);
  }
  ~AnyAddressSocket() { close(fd); }
  AnyAddressSocket(const AnyAddressSocket&) = delete;
  AnyAddressSocket& operator=(const AnyAddressSocket&) = delete;

  // Whether a datagram came within 300 ms (and takes it).
  [[nodiscard]] bool received() const {
    pollfd wait{fd, POLLIN, 0};
    if (poll(&wait, 1, 300) != 1) {
      return false;
    }
    char byte = 0;
    return recv(fd, &byte, 1, 0) >= 0;
  }

  int fd;
  unsigned port = 0;
};

void send_from_here(unsigned port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
  REQUIRE(sendto(fd, "x", 1, 0, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 1);
  close(fd);
}

// From the peer namespace, to this namespace's vd address.
void send_from_peer(unsigned port) {
  const char* const peer = std::getenv("NEEDLESTEER_PEER_NETNS");
  REQUIRE(peer != nullptr);
  const std::string command = std::string("ip netns exec ") + peer +
                              " /usr/bin/python3 -c \"import socket; socket.socket(socket.AF_INET, "
                              "socket.SOCK_DGRAM).sendto(b'x', ('10.231.0.1', " +
                              std::to_string(port) + "))\"";
  REQUIRE(std::system(command.c_str()) == 0);
}

}  // namespace

TEST_CASE("A socket filtered to lo takes loopback datagrams and drops another interface's",
          "[ipc][netns]") {
  const AnyAddressSocket unfiltered;
  const std::vector<int> before = ipc::udp_sockets();
  const AnyAddressSocket lo_only;
  CHECK(ipc::accept_only_from({"lo"}, before) == 1);
  const std::vector<int> before_second = ipc::udp_sockets();
  const AnyAddressSocket lo_and_vd;
  CHECK(ipc::accept_only_from({"lo", "vd"}, before_second) == 1);
  for (const AnyAddressSocket* socket : {&unfiltered, &lo_only, &lo_and_vd}) {
    send_from_here(socket->port);
    CHECK(socket->received());
    send_from_peer(socket->port);
  }
  CHECK(unfiltered.received());  // the peer's datagram reaches the machine
  CHECK_FALSE(lo_only.received());
  CHECK(lo_and_vd.received());
}

TEST_CASE("A participant with named interfaces filters each of Cyclone's sockets", "[ipc][netns]") {
  const std::vector<int> before = ipc::udp_sockets();
  ipc::DdsSettings settings;
  settings.domain_id = 17;
  settings.config = ipc::loopback_config();
  settings.interfaces = {"lo"};
  const ipc::Participant participant(settings);
  int sockets = 0;
  for (const int fd : ipc::udp_sockets()) {
    if (std::find(before.begin(), before.end(), fd) != before.end()) {
      continue;
    }
    ++sockets;
    socklen_t instructions = 0;  // SO_GET_FILTER with no buffer: the program's length
    CHECK(getsockopt(fd, SOL_SOCKET, SO_GET_FILTER, nullptr, &instructions) == 0);
    CHECK(instructions == 4);  // ld ifindex, jeq lo, drop, accept
  }
  CHECK(sockets >= 2);  // Cyclone's discovery and data sockets at least
}

TEST_CASE("An interface that does not exist is an error naming it", "[ipc][netns]") {
  CHECK_THROWS_WITH(ipc::accept_only_from({"lo", "eth9"}, {}),
                    "DDS interface \"eth9\": no such network interface on this machine");
}
