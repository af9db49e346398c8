#pragma once
// A fake OptoForce / OnRobot Ethernet DAQ on 127.0.0.1 (ephemeral port): logs the 8-byte commands
// it receives, answers "start streaming" with a record, and then streams records (big-endian,
// 36 bytes, written byte by byte from docs/yumi_facts.md §5). Records come from one of three
// places: stream() repeats fixed counts every period (the adapter's unit tests), publish() sends
// one record at once (the fake controller, one per sample of the simulated sensor), send() puts
// raw bytes on the wire. set_garbage() replaces every record with bytes that are not a record.

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "loopback/udp_peer.hpp"

namespace wrench_balancing::loopback {

/// 36-byte record, big-endian, written byte by byte (docs/yumi_facts.md §5).
inline std::vector<std::uint8_t> optoforce_record(std::uint32_t sequence, std::uint32_t counter,
                                                  std::uint32_t status,
                                                  const std::array<std::int32_t, 6>& counts) {
  std::vector<std::uint8_t> b;
  b.reserve(36);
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
  explicit FakeOptoForce(int ignore_starts = 0)
      : peer_("FakeOptoForce"), ignore_starts_(ignore_starts) {
    thread_ = std::thread([this] { run(); });
  }
  ~FakeOptoForce() {
    stop_ = true;
    thread_.join();
  }
  FakeOptoForce(const FakeOptoForce&) = delete;
  FakeOptoForce& operator=(const FakeOptoForce&) = delete;

  std::uint16_t port() const { return peer_.port(); }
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
  /// Sends one record with these counts and status word now, when the client has started the
  /// stream; the counts also become the answer to the next "start". Returns whether it was sent.
  bool publish(const std::array<std::int32_t, 6>& counts, std::uint32_t status) {
    std::lock_guard<std::mutex> lock(mutex_);
    counts_ = counts;
    status_ = status;
    if (!streaming_) return false;
    send_record_locked();
    return true;
  }
  /// While on, every record is replaced by a datagram that is not one (wrong size, noise).
  void set_garbage(bool on) {
    std::lock_guard<std::mutex> lock(mutex_);
    garbage_ = on;
  }
  /// The answer to a (not ignored) start: one record with this sequence.
  void set_hello_sequence(std::uint32_t s) {
    std::lock_guard<std::mutex> lock(mutex_);
    next_sequence_ = s;
  }
  bool streaming() {
    std::lock_guard<std::mutex> lock(mutex_);
    return streaming_;
  }
  /// Records (or garbage datagrams in their place) sent so far.
  std::uint64_t records_sent() {
    std::lock_guard<std::mutex> lock(mutex_);
    return records_sent_;
  }

 private:
  void send_locked(const std::vector<std::uint8_t>& bytes) {
    if (peer_.has_destination()) peer_.send(bytes);
  }
  void send_record_locked() {
    ++records_sent_;
    if (garbage_) {
      // 35 bytes: one short of a record, its content noise from the sequence.
      std::vector<std::uint8_t> noise(35);
      for (std::size_t k = 0; k < noise.size(); ++k) {
        noise[k] = static_cast<std::uint8_t>((next_sequence_ * 2654435761u) >> (k % 24));
      }
      ++next_sequence_;
      send_locked(noise);
      return;
    }
    send_locked(optoforce_record(next_sequence_++, 0, status_, counts_));
  }
  void run() {
    auto next = std::chrono::steady_clock::now();
    std::uint8_t b[64];
    while (!stop_) {
      sockaddr_in from{};
      const long len = peer_.receive(b, sizeof(b), 1, &from);
      if (len == 8) {
        DaqCommand c;
        c.header = static_cast<std::uint16_t>((b[0] << 8) | b[1]);
        c.command = static_cast<std::uint16_t>((b[2] << 8) | b[3]);
        c.data = (static_cast<std::uint32_t>(b[4]) << 24) |
                 (static_cast<std::uint32_t>(b[5]) << 16) |
                 (static_cast<std::uint32_t>(b[6]) << 8) | b[7];
        std::lock_guard<std::mutex> lock(mutex_);
        commands_.push_back(c);
        peer_.set_destination(from);
        if (c.command == 0x0002) {
          if (ignore_starts_ > 0) {
            --ignore_starts_;
          } else {
            streaming_ = true;
            send_record_locked();
          }
        } else if (c.command == 0x0000) {
          streaming_ = false;
        }
      }
      std::lock_guard<std::mutex> lock(mutex_);
      if (streaming_ && period_.count() > 0 && std::chrono::steady_clock::now() >= next) {
        send_record_locked();
        next = std::chrono::steady_clock::now() + period_;
      }
    }
  }

  UdpPeer peer_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  int ignore_starts_ = 0;
  std::vector<DaqCommand> commands_;
  bool streaming_ = false;
  bool garbage_ = false;
  std::uint32_t next_sequence_ = 1;
  std::uint32_t status_ = 0;
  std::uint64_t records_sent_ = 0;
  std::chrono::microseconds period_{0};
  std::array<std::int32_t, 6> counts_{};
};

}  // namespace wrench_balancing::loopback
