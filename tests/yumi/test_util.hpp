#pragma once
// Small helpers shared by the YuMi adapter tests.

#include <chrono>
#include <thread>

namespace wrench_balancing::yumi::test {

/// Polls `predicate` every 0.5 ms until it holds or `timeout_s` passes; returns its last value.
template <typename Predicate>
bool wait_until(Predicate predicate, double timeout_s = 2.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!predicate()) {
    if (std::chrono::steady_clock::now() >= deadline) return predicate();
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return true;
}

}  // namespace wrench_balancing::yumi::test
