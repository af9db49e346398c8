#include "udp_socket.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace wrench_balancing::yumi::detail {

bool make_address(const std::string& ip, std::uint16_t port, sockaddr_in& out) noexcept {
  std::memset(&out, 0, sizeof(out));
  out.sin_family = AF_INET;
  out.sin_port = htons(port);
  return inet_pton(AF_INET, ip.c_str(), &out.sin_addr) == 1;
}

std::string to_string(const sockaddr_in& address) {
  char ip[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &address.sin_addr, ip, sizeof(ip));
  return std::string(ip) + ":" + std::to_string(ntohs(address.sin_port));
}

UdpSocket::~UdpSocket() { close(); }

std::string UdpSocket::open(const std::string& ip, std::uint16_t port) {
  close();
  sockaddr_in address{};
  if (!make_address(ip, port, address)) return "'" + ip + "' is not an IPv4 address";
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) return std::string("socket(): ") + std::strerror(errno);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    const std::string why = std::strerror(errno);
    close();
    return "cannot bind UDP " + ip + ":" + std::to_string(port) + ": " + why;
  }
  return "";
}

void UdpSocket::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::uint16_t UdpSocket::local_port() const noexcept {
  sockaddr_in address{};
  socklen_t length = sizeof(address);
  if (fd_ < 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    return 0;
  }
  return ntohs(address.sin_port);
}

long UdpSocket::receive(std::uint8_t* buffer, std::size_t capacity, sockaddr_in& from,
                        int timeout_ms) noexcept {
  if (fd_ < 0) return -1;
  pollfd p{};
  p.fd = fd_;
  p.events = POLLIN;
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready == 0) return 0;
  if (ready < 0) return errno == EINTR ? 0 : -1;
  socklen_t length = sizeof(from);
  const ssize_t n =
      ::recvfrom(fd_, buffer, capacity, MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &length);
  if (n < 0) {
    // ICMP "port unreachable" from an earlier send surfaces here: not fatal for UDP.
    return (errno == EAGAIN || errno == EINTR || errno == ECONNREFUSED) ? 0 : -1;
  }
  return static_cast<long>(n);
}

bool UdpSocket::send_to(const std::uint8_t* data, std::size_t size,
                        const sockaddr_in& to) noexcept {
  if (fd_ < 0) return false;
  const ssize_t n =
      ::sendto(fd_, data, size, MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&to), sizeof(to));
  return n >= 0 && static_cast<std::size_t>(n) == size;
}

}  // namespace wrench_balancing::yumi::detail
