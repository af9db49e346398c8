#pragma once
/// @file
/// Umbrella header of wrench_balancing::sim: the simulated cells (mock; MuJoCo when built), the
/// scenario format and the episode runner, on top of the whole library.

#include <wrench_balancing/backend/simulated_cell.hpp>
#include <wrench_balancing/mock/mock_cell.hpp>
#include <wrench_balancing/scenario/scenario.hpp>
#include <wrench_balancing/sim/episode.hpp>
#include <wrench_balancing/sim/run_configuration.hpp>
#include <wrench_balancing/sim/sweep.hpp>
#include <wrench_balancing/wrench_balancing.hpp>
