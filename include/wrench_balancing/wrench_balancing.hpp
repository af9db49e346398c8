#pragma once
/// @file
/// Umbrella header: includes the whole public API. Prefer the specific headers in your code.

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/math.hpp>
#include <wrench_balancing/core/status.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/core/version.hpp>
#include <wrench_balancing/core/wrench.hpp>
#include <wrench_balancing/model/wrench_model.hpp>
