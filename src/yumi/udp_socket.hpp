#pragma once
// Internal: a minimal IPv4 UDP socket (POSIX) for the EGM and F/T sensor clients.

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace wrench_balancing::yumi::detail {

/// Parses a dotted IPv4 address and a port into `out`; false for a malformed address.
bool make_address(const std::string& ip, std::uint16_t port, sockaddr_in& out) noexcept;
/// "a.b.c.d:port".
std::string to_string(const sockaddr_in& address);

/// Owns one UDP socket. Not copyable; movable only by being held in a unique_ptr.
class UdpSocket {
 public:
  UdpSocket() = default;
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Opens the socket and binds it to ip:port (port 0 = ephemeral); "" on success, else why.
  std::string open(const std::string& ip, std::uint16_t port);
  void close() noexcept;
  bool is_open() const noexcept { return fd_ >= 0; }
  /// The locally bound port (host order).
  std::uint16_t local_port() const noexcept;
  /// Waits up to timeout_ms for a datagram; returns its size, 0 on timeout, -1 on error.
  /// `from` receives the sender.
  long receive(std::uint8_t* buffer, std::size_t capacity, sockaddr_in& from,
               int timeout_ms) noexcept;
  /// Sends one datagram; true if the whole datagram was handed to the kernel.
  bool send_to(const std::uint8_t* data, std::size_t size, const sockaddr_in& to) noexcept;

 private:
  int fd_ = -1;
};

}  // namespace wrench_balancing::yumi::detail
