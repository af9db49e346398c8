#pragma once
// The samples CSV of `wrench_balancing estimate --samples FILE.csv` (format: docs/estimation.md,
// "CSV input"). Apart from the command so that its fuzz harness (tests/fuzz/) links it alone.

#include <array>
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

#include <wrench_balancing/estimation/com_kalman_filter.hpp>

#include "usage_error.hpp"

namespace wrench_balancing::cli {

/// A strict CSV reader: one header row naming exactly the 19 columns (any order), then one
/// sample per row; blank lines and lines starting with '#' are skipped. `nan` and `inf` values
/// are read (the filter rejects them); anything else that is not a number is an error. Errors are
/// UsageError naming the source, line and column.
class SampleReader {
 public:
  /// Reads the header row from `in`, which must outlive the reader; `source` names the input in
  /// messages (the file's path). Throws UsageError for a missing or malformed header.
  SampleReader(std::istream& in, std::string source);

  /// Reads the next sample: time `t` [s] (finite) and the measurement (tray frame T, SI units).
  /// Returns false at the end of the input; throws UsageError for a malformed row.
  bool next(double& t, estimation::ComMeasurement& m);

  /// Line of the row read last (1-based).
  std::size_t line_number() const noexcept { return line_number_; }

 private:
  static std::vector<std::string> split(const std::string& line);
  static std::string expected_header();
  UsageError error(std::size_t column, const std::string& what) const;
  bool next_line(std::string& line);

  std::istream& in_;
  std::string source_;
  std::size_t line_number_ = 0;
  std::size_t width_ = 0;
  std::array<std::size_t, 19> index_{};
};

}  // namespace wrench_balancing::cli
