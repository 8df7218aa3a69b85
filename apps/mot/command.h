#pragma once
// The `mot` command's subcommands, one file each (info.cpp, solve.cpp, run.cpp, sim.cpp; main.cpp parses the
// command line with CLI11 and calls them). Each returns the exit status (main.cpp's header lists them) and
// throws on an error that main.cpp reports as "mot: <message>", rc 1.
#include <string>

#include "mot/io/problem_file.h"
#include "mot/model/model_interface.h"

namespace mot::app {

/// What solve, run and sim are given.
struct ProblemArgs {
  std::string file, out;
  bool mat = false, plot = true, html = false;
  std::string joints;  ///< --joints J1,J2: the plots' and the replay's joints
  io::LoadOverrides overrides;
};

int info(const std::string& path, const model::LoadOptions& options);
int solve(const ProblemArgs& args);
int run(const ProblemArgs& args);
int simulate(const ProblemArgs& args);

}  // namespace mot::app
