#include "ipc/interface_filter.hpp"

#include <linux/filter.h>
#include <net/if.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "ipc/dds_error.hpp"

namespace needlesteer::ipc {

namespace {

bool is_udp_socket(int fd) {
  int domain = 0;
  int type = 0;
  int protocol = 0;
  socklen_t size = sizeof(int);
  return getsockopt(fd, SOL_SOCKET, SO_DOMAIN, &domain, &size) == 0 &&
         (domain == AF_INET || domain == AF_INET6) &&
         getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &size) == 0 && type == SOCK_DGRAM &&
         getsockopt(fd, SOL_SOCKET, SO_PROTOCOL, &protocol, &size) == 0 && protocol == IPPROTO_UDP;
}

// ld ifindex; one "jeq index, accept" per interface; ret 0 (drop); accept: ret all bytes.
std::vector<sock_filter> filter_program(const std::vector<unsigned>& indices) {
  const auto n = static_cast<unsigned char>(indices.size());
  std::vector<sock_filter> program{
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, static_cast<__u32>(SKF_AD_OFF + SKF_AD_IFINDEX))};
  for (unsigned char k = 0; k < n; ++k) {
    program.push_back(
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, indices[k], static_cast<unsigned char>(n - k), 0));
  }
  program.push_back(BPF_STMT(BPF_RET | BPF_K, 0));
  program.push_back(BPF_STMT(BPF_RET | BPF_K, 0xFFFFFFFFU));
  return program;
}

std::vector<unsigned> interface_indices(const std::vector<std::string>& interfaces) {
  if (interfaces.size() > 32) {
    throw DdsError("DDS interfaces: " + std::to_string(interfaces.size()) +
                   " named, allowed up to 32");
  }
  std::vector<unsigned> indices;
  for (const std::string& name : interfaces) {
    const unsigned index = if_nametoindex(name.c_str());
    if (index == 0) {
      throw DdsError("DDS interface \"" + name + "\": no such network interface on this machine");
    }
    indices.push_back(index);
  }
  return indices;
}

}  // namespace

std::vector<int> udp_sockets() {
  std::vector<int> sockets;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) {
    const int fd = std::atoi(entry.path().filename().c_str());
    if (is_udp_socket(fd)) {
      sockets.push_back(fd);
    }
  }
  std::sort(sockets.begin(), sockets.end());
  return sockets;
}

int accept_only_from(const std::vector<std::string>& interfaces, const std::vector<int>& before) {
  std::vector<sock_filter> program = filter_program(interface_indices(interfaces));
  const sock_fprog filter{static_cast<unsigned short>(program.size()), program.data()};
  int filtered = 0;
  for (const int fd : udp_sockets()) {
    if (std::binary_search(before.begin(), before.end(), fd)) {
      continue;
    }
    if (setsockopt(fd, SOL_SOCKET, SO_ATTACH_FILTER, &filter, sizeof filter) != 0) {
      throw DdsError("DDS interfaces: a socket filter could not be attached to socket " +
                     std::to_string(fd));
    }
    ++filtered;
  }
  return filtered;
}

}  // namespace needlesteer::ipc
