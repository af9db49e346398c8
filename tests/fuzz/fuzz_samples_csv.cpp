// Fuzzes the samples CSV of `wrench_balancing estimate` (cli::SampleReader, src/cli/samples_csv.*)
// and feeds what it reads to the estimator, as the command does. Checks (docs/fuzzing.md):
// - a malformed file raises cli::UsageError, the documented error (the only exception caught);
// - every sample read has a finite time t;
// - whatever the values (nan, inf, 1e308), the estimator's state and covariance stay finite:
//   a bad sample is rejected with a status, never folded into the estimate.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include <wrench_balancing/estimation/com_estimator.hpp>

#include "cli/samples_csv.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace wb = wrench_balancing;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    wb::cli::SampleReader reader(in, "fuzz.csv");
    wb::estimation::ComEstimator estimator;
    double t = 0.0;
    wb::estimation::ComMeasurement m;
    while (reader.next(t, m)) {
      WB_FUZZ_CHECK(std::isfinite(t), "a sample with a non-finite time");
      const wb::estimation::ComEstimatorResult r = estimator.update(m, t);
      // The command stops at a decreasing time, so does this.
      if (r.filter.status == wb::estimation::ComUpdateStatus::kInvalidTimeStep) break;
      WB_FUZZ_CHECK(estimator.filter().in_plane_estimate().allFinite(),
                    "the COM estimate became non-finite");
      WB_FUZZ_CHECK(estimator.filter().covariance().allFinite(),
                    "the covariance became non-finite");
    }
  } catch (const wb::cli::UsageError& e) {
    WB_FUZZ_CHECK(std::string(e.what()).rfind("fuzz.csv", 0) == 0,
                  "a UsageError that does not start with the source name");
  }
  return 0;
}
