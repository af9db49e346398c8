#pragma once
// The outcome of one NLopt run as an OptimizationStatus: the one place that knows which
// exceptions NLopt's C++ API throws and what each means (private to the optimiser; the tests
// include it to prove the mapping, tests/optimization/nlopt_outcome_test.cpp).
//
// nlopt::opt::optimize() reports failures as exceptions (NLopt reference, "Exceptions" of the C++
// reference): std::runtime_error (generic failure, NLOPT_FAILURE), std::invalid_argument (invalid
// arguments, NLOPT_INVALID_ARGS), std::bad_alloc (out of memory, NLOPT_OUT_OF_MEMORY),
// nlopt::roundoff_limited (a result, usually at the optimum) and nlopt::forced_stop. An exception
// thrown by the objective or a constraint is caught by NLopt's wrapper, stops the run and comes
// back from optimize(): std::bad_alloc, std::invalid_argument, roundoff_limited and forced_stop as
// themselves, anything else as std::runtime_error (nlopt.hpp, myfunc/mymfunc).
//
// Every failure is kSolverFailure, which to_status() reports as Status::kInternalError: the
// problem and the options were validated before the run, so NLopt refusing them, running out of
// memory or failing is a fault of the library or its dependency, never bad input. Exceptions
// that do not come from NLopt (a std::logic_error of our own code outside the callbacks) are not
// caught here: they are bugs and propagate.

#include <new>
#include <stdexcept>

#include <nlopt.hpp>

#include <wrench_balancing/optimization/balancing_solver.hpp>

namespace wrench_balancing::optimization::detail {

/// The status of a run that returned `result` (a positive NLopt result is success).
inline OptimizationStatus optimization_status(nlopt::result result) noexcept {
  switch (result) {
    case nlopt::MAXEVAL_REACHED:
    case nlopt::MAXTIME_REACHED:
      return OptimizationStatus::kMaxEvaluations;
    case nlopt::ROUNDOFF_LIMITED:
      return OptimizationStatus::kRoundoffLimited;
    case nlopt::FORCED_STOP:
      return OptimizationStatus::kStopped;
    default:
      return result > 0 ? OptimizationStatus::kConverged : OptimizationStatus::kSolverFailure;
  }
}

/// Runs `optimize` (a callable returning the nlopt::result of nlopt::opt::optimize) and maps its
/// result or NLopt's exception to an OptimizationStatus.
template <typename Optimize>
OptimizationStatus run_nlopt(Optimize&& optimize) {
  try {
    return optimization_status(optimize());
  } catch (const nlopt::roundoff_limited&) {  // before std::runtime_error: it derives from it
    return OptimizationStatus::kRoundoffLimited;
  } catch (const nlopt::forced_stop&) {
    return OptimizationStatus::kStopped;
  } catch (const std::bad_alloc&) {  // NLOPT_OUT_OF_MEMORY: a resource failure, not bad input
    return OptimizationStatus::kSolverFailure;
  } catch (const std::invalid_argument&) {  // NLOPT_INVALID_ARGS on validated input: our fault
    return OptimizationStatus::kSolverFailure;
  } catch (const std::runtime_error&) {  // NLOPT_FAILURE, or a callback threw something else
    return OptimizationStatus::kSolverFailure;
  }
}

}  // namespace wrench_balancing::optimization::detail
