// NLopt's exceptions map to the optimiser's statuses in their tier (src/optimization/
// nlopt_outcome.hpp): out of memory and NLopt's own failures are internal errors, never
// kInvalidInput; roundoff and forced stop are results; a bug of ours outside NLopt propagates.
#include "optimization/nlopt_outcome.hpp"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <vector>

#include <nlopt.hpp>

namespace wrench_balancing::optimization {
namespace {

using detail::run_nlopt;

TEST(NloptOutcome, ResultCodesMapToStatuses) {
  using detail::optimization_status;
  EXPECT_EQ(optimization_status(nlopt::SUCCESS), OptimizationStatus::kConverged);
  EXPECT_EQ(optimization_status(nlopt::FTOL_REACHED), OptimizationStatus::kConverged);
  EXPECT_EQ(optimization_status(nlopt::XTOL_REACHED), OptimizationStatus::kConverged);
  EXPECT_EQ(optimization_status(nlopt::MAXEVAL_REACHED), OptimizationStatus::kMaxEvaluations);
  EXPECT_EQ(optimization_status(nlopt::MAXTIME_REACHED), OptimizationStatus::kMaxEvaluations);
  EXPECT_EQ(optimization_status(nlopt::ROUNDOFF_LIMITED), OptimizationStatus::kRoundoffLimited);
  EXPECT_EQ(optimization_status(nlopt::FORCED_STOP), OptimizationStatus::kStopped);
  EXPECT_EQ(optimization_status(nlopt::FAILURE), OptimizationStatus::kSolverFailure);
  EXPECT_EQ(optimization_status(nlopt::OUT_OF_MEMORY), OptimizationStatus::kSolverFailure);
  EXPECT_EQ(optimization_status(nlopt::INVALID_ARGS), OptimizationStatus::kSolverFailure);
}

TEST(NloptOutcome, OutOfMemoryIsAnInternalErrorNotBadInput) {
  const OptimizationStatus s = run_nlopt([]() -> nlopt::result { throw std::bad_alloc(); });
  EXPECT_EQ(s, OptimizationStatus::kSolverFailure);
  EXPECT_EQ(to_status(s), Status::kInternalError);
  EXPECT_NE(to_status(s), Status::kInvalidInput);
}

TEST(NloptOutcome, NloptExceptionsMapToTheirStatus) {
  EXPECT_EQ(run_nlopt([]() -> nlopt::result { throw nlopt::roundoff_limited(); }),
            OptimizationStatus::kRoundoffLimited);
  EXPECT_EQ(run_nlopt([]() -> nlopt::result { throw nlopt::forced_stop(); }),
            OptimizationStatus::kStopped);
  const OptimizationStatus invalid =
      run_nlopt([]() -> nlopt::result { throw std::invalid_argument("nlopt invalid argument"); });
  EXPECT_EQ(to_status(invalid), Status::kInternalError);  // validated input: NLopt refusing it
  const OptimizationStatus failure =
      run_nlopt([]() -> nlopt::result { throw std::runtime_error("nlopt failure"); });
  EXPECT_EQ(to_status(failure), Status::kInternalError);
  EXPECT_EQ(run_nlopt([] { return nlopt::XTOL_REACHED; }), OptimizationStatus::kConverged);
}

TEST(NloptOutcome, LogicErrorsOutsideNloptPropagate) {
  EXPECT_THROW(run_nlopt([]() -> nlopt::result { throw std::out_of_range("a bug"); }),
               std::out_of_range);
  EXPECT_THROW(run_nlopt([]() -> nlopt::result { throw std::length_error("a bug"); }),
               std::length_error);
  EXPECT_THROW(run_nlopt([]() -> nlopt::result { throw 42; }), int);
}

// Through the real NLopt: an objective that throws stops the run, and NLopt rethrows it from
// optimize() (nlopt.hpp), so out of memory in a callback is still kInternalError.
template <typename Throw>
OptimizationStatus run_real_nlopt(Throw thrower) {
  return run_nlopt([&] {
    nlopt::opt opt(nlopt::LN_COBYLA, 2);
    opt.set_min_objective(
        [](const std::vector<double>&, std::vector<double>&, void* data) -> double {
          (*static_cast<Throw*>(data))();
          return 0.0;
        },
        &thrower);
    opt.set_maxeval(10);
    std::vector<double> x{0.1, 0.2};
    double f = 0.0;
    return opt.optimize(x, f);
  });
}

TEST(NloptOutcome, ExceptionsFromCallbacksComeBackThroughNlopt) {
  EXPECT_EQ(to_status(run_real_nlopt([] { throw std::bad_alloc(); })), Status::kInternalError);
  EXPECT_EQ(run_real_nlopt([] { throw nlopt::forced_stop(); }), OptimizationStatus::kStopped);
  // NLopt turns any other exception of a callback into NLOPT_FAILURE (std::runtime_error).
  EXPECT_EQ(to_status(run_real_nlopt([] { throw std::logic_error("a bug"); })),
            Status::kInternalError);
  EXPECT_NE(to_status(run_real_nlopt([] {})), Status::kInternalError);
}

}  // namespace
}  // namespace wrench_balancing::optimization
