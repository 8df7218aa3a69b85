#pragma once
// Helpers of the mot::io tests: small YAML files written into the test's temporary directory, and running the
// `mot` command.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/test_utils.h"

namespace mot::io::testing {

/// Writes `text` to TempDir()/name and returns the path. "@COMAN@" is replaced by the COMAN URDF's path,
/// "@COMAN_SRDF@" by its SRDF's.
inline std::string writeYaml(const std::string& name, std::string text) {
  const std::string coman = mot::testing::modelPath("coman/coman_floating_base.urdf");
  const std::string srdf = mot::testing::modelPath("coman/coman_floating_base.srdf");
  for (std::size_t pos; (pos = text.find("@COMAN_SRDF@")) != std::string::npos;) text.replace(pos, 12, srdf);
  for (std::size_t pos; (pos = text.find("@COMAN@")) != std::string::npos;) text.replace(pos, 7, coman);
  const std::string dir = ::testing::TempDir() + "mot_io";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/// Runs a shell command; returns its standard output, and its exit status in `status`.
inline std::string runCommand(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    status = -1;
    return out;
  }
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int rc = pclose(pipe);
  status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

}  // namespace mot::io::testing
