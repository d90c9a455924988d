// Runs the mvdc command line tool (MVDC_CLI, the path CMake gives the test target) in a shell and
// collects what it prints, for the tests of every subcommand.
#pragma once

#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace mvdc::test {

struct CliResult {
  int status;          ///< the exit status (-1: killed by a signal)
  std::string output;  ///< what it printed (with the default redirect: stdout and stderr)
};

/// `mvdc ARGUMENTS REDIRECT`; `redirect` is the shell redirections (default: stderr with stdout).
inline CliResult run_cli(const std::string& arguments, const std::string& redirect = "2>&1") {
  const std::string command = std::string(MVDC_CLI) + " " + arguments + " " + redirect;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace mvdc::test
