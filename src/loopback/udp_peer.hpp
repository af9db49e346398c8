#pragma once
// Internal to the loopback fakes (and their tests): one IPv4 UDP socket bound to 127.0.0.1 on an
// ephemeral port, with a default destination. The fake controller's EGM channels, its F/T DAQs
// and the scripted test robots all talk through it. Not real-time code: it throws on setup
// errors and may allocate in receive().

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wrench_balancing::loopback {

class UdpPeer {
 public:
  /// Binds 127.0.0.1:0; throws std::runtime_error naming `who` when the socket cannot be opened.
  explicit UdpPeer(const std::string& who = "UdpPeer") {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t n = sizeof(local);
    if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof(local)) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &n) != 0) {
      const std::string why = std::strerror(errno);
      if (fd_ >= 0) ::close(fd_);
      throw std::runtime_error(who + ": cannot bind a UDP socket on 127.0.0.1: " + why);
    }
    port_ = ntohs(local.sin_port);
  }
  ~UdpPeer() { ::close(fd_); }
  UdpPeer(const UdpPeer&) = delete;
  UdpPeer& operator=(const UdpPeer&) = delete;

  /// The bound local port (host order).
  std::uint16_t port() const noexcept { return port_; }
  /// Where send() goes: 127.0.0.1:port.
  void set_destination(std::uint16_t port) noexcept {
    destination_ = {};
    destination_.sin_family = AF_INET;
    destination_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    destination_.sin_port = htons(port);
    has_destination_ = true;
  }
  /// Where send() goes: the given address (e.g. the sender of a received datagram).
  void set_destination(const sockaddr_in& to) noexcept {
    destination_ = to;
    has_destination_ = true;
  }
  bool has_destination() const noexcept { return has_destination_; }

  /// Sends one datagram to the destination; false when there is none or the kernel refused it.
  bool send(const std::uint8_t* data, std::size_t size) noexcept {
    if (!has_destination_) return false;
    return ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&destination_),
                    sizeof(destination_)) == static_cast<ssize_t>(size);
  }
  bool send(const std::vector<std::uint8_t>& bytes) noexcept {
    return send(bytes.data(), bytes.size());
  }

  /// Waits up to timeout_ms (0: does not wait) for one datagram into `buffer`; returns its size,
  /// 0 when none came, -1 on error. `from` (if given) receives the sender.
  long receive(std::uint8_t* buffer, std::size_t capacity, int timeout_ms,
               sockaddr_in* from = nullptr) noexcept {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return 0;
    sockaddr_in sender{};
    socklen_t n = sizeof(sender);
    const ssize_t got =
        ::recvfrom(fd_, buffer, capacity, 0, reinterpret_cast<sockaddr*>(&sender), &n);
    if (got < 0) return -1;
    if (from != nullptr) *from = sender;
    return static_cast<long>(got);
  }
  /// One datagram (up to 64 KiB) or nothing within timeout_ms.
  std::optional<std::vector<std::uint8_t>> receive(int timeout_ms) {
    std::vector<std::uint8_t> buffer(65536);
    const long n = receive(buffer.data(), buffer.size(), timeout_ms);
    if (n <= 0) return std::nullopt;
    buffer.resize(static_cast<std::size_t>(n));
    return buffer;
  }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  sockaddr_in destination_{};
  bool has_destination_ = false;
};

}  // namespace wrench_balancing::loopback
