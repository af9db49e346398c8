#pragma once
// Invariant checks for the fuzz harnesses. A failed check prints what was violated and aborts:
// libFuzzer saves the input as a crash, and the corpus replay test fails.

#include <cstdio>
#include <cstdlib>

namespace wrench_balancing::fuzz {

[[noreturn]] inline void check_failed(const char* file, int line, const char* what) {
  std::fprintf(stderr, "%s:%d: fuzz invariant violated: %s\n", file, line, what);
  std::abort();
}

}  // namespace wrench_balancing::fuzz

/// Aborts with `what` when `condition` is false (in every build type, unlike assert()).
#define WB_FUZZ_CHECK(condition, what) \
  ((condition) ? static_cast<void>(0)  \
               : ::wrench_balancing::fuzz::check_failed(__FILE__, __LINE__, what))
