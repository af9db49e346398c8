#pragma once
// Runs the wrench_balancing binary with arguments and captures exit code, stdout and stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wrench_balancing::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string shell_quote(const std::string& s) {
  std::string quoted = "'";
  for (char c : s) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

inline CliRun run_cli(const std::vector<std::string>& args) {
  static int counter = 0;
  // ctest runs test processes in parallel: the pid keeps their stderr files apart.
  const std::string err_path = ::testing::TempDir() + "wb_cli_stderr_" +
                               std::to_string(static_cast<long>(getpid())) + "_" +
                               std::to_string(++counter);
  std::string command = shell_quote(WRENCH_BALANCING_CLI_PATH);
  for (const auto& a : args) command += " " + shell_quote(a);
  command += " 2>" + shell_quote(err_path);
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err_file(err_path);
  std::stringstream ss;
  ss << err_file.rdbuf();
  run.err = ss.str();
  std::remove(err_path.c_str());
  return run;
}

/// Writes `text` to a file `name` in GoogleTest's temporary directory; returns its path.
inline std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

/// The whole content of a file ("" when it cannot be read).
inline std::string read_file(const std::string& path) {
  std::ifstream file(path);
  std::stringstream s;
  s << file.rdbuf();
  return s.str();
}

}  // namespace wrench_balancing::testing
