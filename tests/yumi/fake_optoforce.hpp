#pragma once
// A fake OptoForce / OnRobot Ethernet DAQ: a UDP server on 127.0.0.1 (ephemeral port) that logs
// the 8-byte commands it receives and answers "start streaming" with records built byte by byte
// (big-endian, 36 bytes). Records can also be sent by hand, or streamed every `period`.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace wrench_balancing::yumi::test {

/// 36-byte record, big-endian, written byte by byte (docs/yumi_facts.md §5).
inline std::vector<std::uint8_t> optoforce_record(std::uint32_t sequence, std::uint32_t counter,
                                                  std::uint32_t status,
                                                  const std::array<std::int32_t, 6>& counts) {
  std::vector<std::uint8_t> b;
  auto put = [&b](std::uint32_t v) {
    b.push_back(static_cast<std::uint8_t>(v >> 24));
    b.push_back(static_cast<std::uint8_t>(v >> 16));
    b.push_back(static_cast<std::uint8_t>(v >> 8));
    b.push_back(static_cast<std::uint8_t>(v));
  };
  put(sequence);
  put(counter);
  put(status);
  for (std::int32_t c : counts) put(static_cast<std::uint32_t>(c));
  return b;
}

struct DaqCommand {
  std::uint16_t header = 0;
  std::uint16_t command = 0;
  std::uint32_t data = 0;
};

class FakeOptoForce {
 public:
  /// ignore_starts: how many "start" commands are dropped before answering (UDP loss).
  explicit FakeOptoForce(int ignore_starts = 0) : ignore_starts_(ignore_starts) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t n = sizeof(local);
    if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof(local)) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &n) != 0) {
      throw std::runtime_error("FakeOptoForce: cannot bind");
    }
    port_ = ntohs(local.sin_port);
    thread_ = std::thread([this] { run(); });
  }
  ~FakeOptoForce() {
    stop_ = true;
    thread_.join();
    ::close(fd_);
  }
  FakeOptoForce(const FakeOptoForce&) = delete;
  FakeOptoForce& operator=(const FakeOptoForce&) = delete;

  std::uint16_t port() const { return port_; }
  std::vector<DaqCommand> commands() {
    std::lock_guard<std::mutex> lock(mutex_);
    return commands_;
  }
  std::size_t count(std::uint16_t command) {
    std::size_t n = 0;
    for (const auto& c : commands()) n += c.command == command ? 1 : 0;
    return n;
  }
  /// Sends raw bytes to the client (known once it sent a command).
  void send(const std::vector<std::uint8_t>& bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    send_locked(bytes);
  }
  /// Streams records with increasing sequence every `period` while streaming is on.
  void stream(std::chrono::microseconds period, std::array<std::int32_t, 6> counts) {
    std::lock_guard<std::mutex> lock(mutex_);
    period_ = period;
    counts_ = counts;
  }
  /// The answer to a (not ignored) start: one record with this sequence.
  void set_hello_sequence(std::uint32_t s) {
    std::lock_guard<std::mutex> lock(mutex_);
    next_sequence_ = s;
  }

 private:
  void send_locked(const std::vector<std::uint8_t>& bytes) {
    if (!has_client_) return;
    ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&client_),
             sizeof(client_));
  }
  void run() {
    auto next = std::chrono::steady_clock::now();
    while (!stop_) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 1) > 0) {
        std::uint8_t b[64];
        sockaddr_in from{};
        socklen_t n = sizeof(from);
        const ssize_t len =
            ::recvfrom(fd_, b, sizeof(b), 0, reinterpret_cast<sockaddr*>(&from), &n);
        if (len == 8) {
          DaqCommand c;
          c.header = static_cast<std::uint16_t>((b[0] << 8) | b[1]);
          c.command = static_cast<std::uint16_t>((b[2] << 8) | b[3]);
          c.data = (static_cast<std::uint32_t>(b[4]) << 24) |
                   (static_cast<std::uint32_t>(b[5]) << 16) |
                   (static_cast<std::uint32_t>(b[6]) << 8) | b[7];
          std::lock_guard<std::mutex> lock(mutex_);
          commands_.push_back(c);
          client_ = from;
          has_client_ = true;
          if (c.command == 0x0002) {
            if (ignore_starts_ > 0) {
              --ignore_starts_;
            } else {
              streaming_ = true;
              send_locked(optoforce_record(next_sequence_++, 0, 0, counts_));
            }
          } else if (c.command == 0x0000) {
            streaming_ = false;
          }
        }
      }
      std::lock_guard<std::mutex> lock(mutex_);
      if (streaming_ && period_.count() > 0 && std::chrono::steady_clock::now() >= next) {
        send_locked(optoforce_record(next_sequence_++, 0, 0, counts_));
        next = std::chrono::steady_clock::now() + period_;
      }
    }
  }

  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  int ignore_starts_ = 0;
  std::vector<DaqCommand> commands_;
  sockaddr_in client_{};
  bool has_client_ = false;
  bool streaming_ = false;
  std::uint32_t next_sequence_ = 1;
  std::chrono::microseconds period_{0};
  std::array<std::int32_t, 6> counts_{};
};

}  // namespace wrench_balancing::yumi::test
