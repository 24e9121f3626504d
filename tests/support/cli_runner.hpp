// Runs the built iceplan CLI as a user would (a child process through the shell) and captures
// what it printed and how it exited: the CLI tests judge exit codes and messages, not internals.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace iceplan::testing {

struct CliRun {
  int exit_code;       // -1 when the child did not exit normally (a signal, or no child)
  std::string output;  // stdout and stderr, interleaved as printed
};

inline CliRun run_cli(const std::string& args) {
  const std::string command = std::string(ICEPLAN_CLI_PATH) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  CliRun run{-1, ""};
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// A fresh, empty directory under the system temp dir, unique per test name.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("iceplan_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace iceplan::testing
