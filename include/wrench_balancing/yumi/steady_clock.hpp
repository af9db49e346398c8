#pragma once
/// @file
/// Wall time for the real cell: a robot::Clock on std::chrono::steady_clock. Every YuMi adapter
/// component stamps its samples with steady_now(), so stamps and Clock::now() share one base.

#include <chrono>
#include <thread>

#include <wrench_balancing/robot/interfaces.hpp>

namespace wrench_balancing::yumi {

/// Seconds on the steady clock (monotonic, arbitrary origin) [s]; noexcept, no allocation.
inline robot::Time steady_now() noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// robot::Clock on the steady clock: now() is steady_now(); sleep_until() blocks the caller.
class SteadyClock final : public robot::Clock {
 public:
  robot::Time now() const noexcept override { return steady_now(); }
  /// Blocks until steady_now() >= t [s]; returns at once for a time in the past.
  void sleep_until(robot::Time t) override {
    const auto target = std::chrono::steady_clock::time_point(
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(t)));
    std::this_thread::sleep_until(target);
  }
};

}  // namespace wrench_balancing::yumi
