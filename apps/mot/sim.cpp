// mot sim: a velocity or inverse-dynamics problem's controller in MuJoCo's physics (mot/io/sim_run.h).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "command.h"
#include "mot/io/sim_run.h"
#include "outputs.h"

namespace mot::app {

int simulate(const ProblemArgs& a) {
  auto p = io::loadProblem(a.file, a.overrides);
  checkJointNames(p, a);
  if (p.isForceProblem())
    throw std::invalid_argument(a.file + ": mot sim needs a velocity or inverse-dynamics problem (this one's x is the "
                                "contact wrenches)");
  std::filesystem::create_directories(a.out);
  const OutputLock lock(a.out);
  const std::string base = outputBase(a);
  std::vector<std::string> written;
  if (!p.run().present)
    std::fprintf(stderr, "mot: %s has no run section: simulating 1 s at dt = %g s\n", a.file.c_str(), p.run().dt);
  ProgressBar bar;
  catchStopSignals();
  const auto result = io::runSimulation(p, runOptions(a, base, bar));
  bool failed = false;
  attemptOutput("the run's files", failed, [&] { writeRunFiles(p, result.run, a, base, written, failed); });
  std::cout << io::summarizeSimulation(p, result);
  attemptOutput("the replay", failed, [&] {
    writeReplay(p, a, base, "sim",
                [&](io::ReplayOptions o) {
                  o.ground_height = result.ground_height;
                  return io::replayJson(p, result.run.log, o);
                },
                written);
  });
  plotAndList(a, base, written, plotEvery(result.run));
  if (result.run.interrupted) return 128 + static_cast<int>(g_signal);
  if (failed) return 1;
  if (!result.error.empty() || result.fell) return 4;
  return result.run.status_counts[0] == result.run.rows ? 0 : 3;
}

}  // namespace mot::app
