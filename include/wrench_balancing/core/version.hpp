#pragma once
/// @file
/// Version of the compiled library (wrench_balancing::wrench_balancing).

namespace wrench_balancing {

/// The library's version, "MAJOR.MINOR.PATCH", as compiled.
const char* version() noexcept;

}  // namespace wrench_balancing
