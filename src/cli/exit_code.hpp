#pragma once
// The tool's exit codes and the one mapping from an exception to its code and message, in its
// own header (no CLI11) so that tests/cli/exit_code_test.cpp can check every tier directly:
//   0 success;
//   2 bad input: a UsageError (command line, a file the user named) or a std::invalid_argument
//     (the library's validation, scenario::ScenarioError); the message names what is wrong;
//   1 internal failure: anything else (std::logic_error other than invalid_argument, a
//     std::runtime_error the commands did not turn into a UsageError, std::bad_alloc, an exception
//     that is not a std::exception); the message says it is a bug and how to report it.
// CLI11's own parse errors (and --help, --version) are answered by main.cpp before this mapping.

#include <exception>
#include <new>
#include <stdexcept>
#include <string>

#include <wrench_balancing/core/version.hpp>

#include "usage_error.hpp"

namespace wrench_balancing::cli {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitInternalError = 1;
inline constexpr int kExitBadInput = 2;

/// What the tool prints on stderr and returns for an error.
struct ErrorReport {
  int exit_code = kExitInternalError;
  std::string message;  ///< one or more lines, ending in '\n'
};

/// The text of an internal error: what failed, that it is a bug, and how to report it.
inline std::string internal_error_message(const std::string& what) {
  return "internal error: " + what + "\nThis is a bug in wrench_balancing " +
         std::string(version()) +
         ", not a problem with your input. Please report it to the maintainers with the full "
         "command line, the files it reads and this message.\n";
}

/// The exit code and message for `error` (an exception caught by main).
inline ErrorReport report_exception(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const UsageError& e) {
    return {kExitBadInput, std::string("error: ") + e.what() + "\n"};
  } catch (const std::invalid_argument& e) {  // includes scenario::ScenarioError
    return {kExitBadInput, std::string("error: ") + e.what() + "\n"};
  } catch (const std::bad_alloc& e) {
    return {kExitInternalError,
            internal_error_message(std::string("out of memory (") + e.what() + ")")};
  } catch (const std::exception& e) {
    return {kExitInternalError, internal_error_message(e.what())};
  } catch (...) {
    return {kExitInternalError,
            internal_error_message("an exception that is not a std::exception")};
  }
}

}  // namespace wrench_balancing::cli
