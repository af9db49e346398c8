#pragma once
// The tool's error for bad input, in its own header so that readers of user files (and their
// fuzz harnesses, tests/fuzz/) can raise it without CLI11.

#include <stdexcept>

namespace wrench_balancing::cli {

/// Bad input on the command line or in a file the user named: exit code 2, message on stderr.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wrench_balancing::cli
