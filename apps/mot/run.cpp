// mot run: a velocity or inverse-dynamics problem's closed-loop kinematic run (mot/io/run.h), or a force
// problem's one solve and its wrench table.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command.h"
#include "mot/io/run.h"
#include "outputs.h"

namespace mot::app {
namespace {

// A force problem: one solve, its wrenches printed and written (DIR/<stem>_wrenches.csv, .mat with --mat).
int forceRun(io::LoadedProblem& p, const ProblemArgs& a, const std::string& base, std::vector<std::string>& written) {
  const auto report = io::solveOnce(p);
  const auto& contacts = *p.contacts();
  std::printf("%s: %s, force problem, %s, stack %s: %s (%.1f us)\n", p.path().c_str(), p.model().name().c_str(),
              p.solverName(), p.stackExpression().c_str(), solvers::toString(report.status), report.solve_us);
  if (report.x.size() != contacts.n()) {
    std::printf("  no solution: the first solve failed, so there are no wrenches to report or write\n");
    return 3;
  }
  std::printf("  %-10s %-52s %s\n", "contact", "world wrench [fx fy fz tx ty tz] (N, N m)", "local force (N)");
  for (int i = 0; i < contacts.size(); ++i) {
    const Eigen::VectorXd local = contacts.localWrench(report.x, i);
    std::printf("  %-10s [", contacts.linkName(i).c_str());
    for (int k = 0; k < contacts.wrenchSize(); ++k) std::printf(" %7.2f", report.x[contacts.offset(i) + k]);
    std::printf(" ]  [");
    for (int k = 0; k < 3; ++k) std::printf(" %7.2f", local[k]);
    std::printf(" ]\n");
  }
  io::writeWrenchCsv(contacts, report.x, base + "_wrenches.csv");
  written.push_back(base + "_wrenches.csv");
  if (a.mat) {
    io::wrenchTable(contacts, report.x).writeMat(base + "_wrenches.mat", "wrenches");
    written.push_back(base + "_wrenches.mat");
  }
  writeReplay(p, a, base, "run",
              [&](const io::ReplayOptions& o) { return io::replayJsonForce(p, report.x, o); }, written);
  std::printf("  files:");
  for (const auto& f : written) std::printf(" %s", f.c_str());
  std::printf("\n");
  return report.status == solvers::Status::Optimal ? 0 : 3;
}

}  // namespace

int run(const ProblemArgs& a) {
  auto p = io::loadProblem(a.file, a.overrides);
  checkJointNames(p, a);
  std::filesystem::create_directories(a.out);
  const OutputLock lock(a.out);
  const std::string base = outputBase(a);
  std::vector<std::string> written;

  if (p.isForceProblem()) return forceRun(p, a, base, written);

  if (!p.run().present)
    std::fprintf(stderr, "mot: %s has no run section: running 1 s at dt = %g s\n", a.file.c_str(), p.run().dt);
  ProgressBar bar;
  catchStopSignals();
  const auto result = io::runClosedLoop(p, runOptions(a, base, bar));
  bool failed = false;
  attemptOutput("the run's files", failed, [&] { writeRunFiles(p, result, a, base, written, failed); });
  std::cout << io::summarize(p, result);
  attemptOutput("the replay", failed, [&] {
    writeReplay(p, a, base, "run", [&](const io::ReplayOptions& o) { return io::replayJson(p, result.log, o); },
                written);
  });
  plotAndList(a, base, written, plotEvery(result));
  if (result.interrupted) return 128 + static_cast<int>(g_signal);
  if (failed) return 1;
  const bool all_optimal = result.status_counts[0] == result.cycles;
  return all_optimal ? 0 : 3;
}

}  // namespace mot::app
