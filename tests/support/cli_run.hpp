// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Runs the doaslam program (DOASLAM_BINARY, set by the test's CMake target) as a user would and
// captures its exit code and output.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace doaslam::testing {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

/// `args` go to a shell after the program path; stderr is merged into the output.
inline CliRun RunDoaslam(const std::string& args) {
  const std::string command = std::string(DOASLAM_BINARY) + " " + args + " 2>&1";
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace doaslam::testing
