#pragma once
// The tool's subcommands register themselves here (one cmd_<name>.cpp file each), so that adding a
// subcommand touches no shared file.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "usage_error.hpp"

namespace wrench_balancing::cli {

struct Command {
  std::string name;
  std::string description;
  /// Adds the subcommand's options to `app` and sets its callback (which does the work).
  std::function<void(CLI::App& app)> setup;
};

inline std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}

/// Called from a static initialiser in each cmd_*.cpp; returns true so it can initialise a bool.
inline bool register_command(Command command) {
  command_registry().push_back(std::move(command));
  return true;
}

}  // namespace wrench_balancing::cli
