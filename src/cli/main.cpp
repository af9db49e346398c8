// wrench_balancing: the command-line front end of the library. Each subcommand lives in its own
// cmd_<name>.cpp and registers itself; this file only parses and maps errors to exit codes:
//   0 success, 1 internal failure (a bug: the message says how to report it), 2 bad input
// (the message on stderr names what is wrong); the mapping is exit_code.hpp.

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include <wrench_balancing/core/version.hpp>

#include "command_registry.hpp"
#include "exit_code.hpp"

int main(int argc, char** argv) {
  using wrench_balancing::cli::command_registry;
  CLI::App app{
      "wrench_balancing: balance the wrenches of a dual-arm robot carrying a tray by sliding its "
      "grippers (Cruciani, Almeida et al., 'Discrete Bimanual Manipulation for Wrench "
      "Balancing')."};
  app.set_version_flag("--version", std::string(wrench_balancing::version()));
  app.require_subcommand(1);
  for (const auto& command : command_registry()) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    command.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n(run with --help for usage)\n";
    return wrench_balancing::cli::kExitBadInput;
  } catch (...) {  // every other exception is classified, by type, in one place (exit_code.hpp)
    const wrench_balancing::cli::ErrorReport report =
        wrench_balancing::cli::report_exception(std::current_exception());
    std::cerr << report.message;
    return report.exit_code;
  }
  return wrench_balancing::cli::kExitSuccess;
}
