// wrench_balancing: the command-line front end of the library. Each subcommand lives in its own
// cmd_<name>.cpp and registers itself; this file only parses and maps errors to exit codes:
//   0 success, 1 internal failure, 2 bad input (message on stderr names what is wrong).

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include <wrench_balancing/core/version.hpp>

#include "command_registry.hpp"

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
    return 2;
  } catch (const wrench_balancing::cli::UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error (a bug in wrench_balancing, not in your input; please report "
                 "it with the command line): "
              << e.what() << "\n";
    return 1;
  }
  return 0;
}
