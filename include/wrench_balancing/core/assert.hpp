#pragma once
/// @file
/// The three error tiers: WB_ASSERT for internal invariants (debug builds only), exceptions for
/// bad arguments at the API boundary (throw_invalid_argument, with the field and its value), and
/// Status values for expected outcomes (status.hpp).

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

namespace wrench_balancing::detail {

[[noreturn]] inline void assertion_failed(const char* expr, const char* msg, const char* file,
                                          int line) noexcept {
  std::fprintf(stderr, "wrench_balancing: internal assertion failed: %s (%s) at %s:%d\n", expr, msg,
               file, line);
  std::abort();
}

}  // namespace wrench_balancing::detail

#ifdef NDEBUG
#define WB_ASSERT(cond, msg) ((void)0)
#else
/// Checks an internal invariant in debug builds; aborts with the expression and location.
#define WB_ASSERT(cond, msg) \
  ((cond) ? (void)0 : ::wrench_balancing::detail::assertion_failed(#cond, msg, __FILE__, __LINE__))
#endif

namespace wrench_balancing {

/// Throws std::invalid_argument with "<where>: <field> = <value>: <problem>".
template <typename Value>
[[noreturn]] void throw_invalid_argument(const std::string& where, const std::string& field,
                                         const Value& value, const std::string& problem) {
  std::ostringstream message;
  message << where << ": " << field << " = " << value << ": " << problem;
  throw std::invalid_argument(message.str());
}

/// Throws std::invalid_argument with "<where>: <problem>".
[[noreturn]] inline void throw_invalid_argument(const std::string& where,
                                                const std::string& problem) {
  throw std::invalid_argument(where + ": " + problem);
}

}  // namespace wrench_balancing
