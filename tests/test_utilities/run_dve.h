#pragma once

// Runs the `dve` binary of this build (DVE_BINARY, set by the test's CMake) and captures what it
// prints. For end-to-end checks of exit codes and messages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

namespace dve::testing {

struct DveResult {
  int exit_code;       ///< process exit status, -1 if it did not exit normally
  std::string output;  ///< stdout and stderr together
};

/// `shell_prefix` runs before the binary in the same shell, e.g. "ulimit -f 16; " or an
/// environment assignment "VAR=value ".
inline DveResult RunDve(const std::string& arguments, const std::string& shell_prefix = "") {
  const std::string command = shell_prefix + DVE_BINARY + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr) << command;
  DveResult result{-1, ""};
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

/// Writes `text` to a file in the test's temporary folder and returns its path.
inline std::string WriteTemporaryFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace dve::testing
