#pragma once
// What mot run and mot sim share: the --out folder (its lock, the files' base path), the progress bar, the
// stop signals, the log's companion files, the replay and the plots.
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "command.h"
#include "mot/io/replay.h"
#include "mot/io/run.h"

namespace mot::app {

/// share/mot (the plotting script, the replay viewer): $MOT_SHARE_DIR; else next to an installed binary
/// (<prefix>/bin/mot -> <prefix>/share/mot); else the build tree's copy of the build this binary came from.
std::filesystem::path shareDir();

/// Progress on stderr, drawn only on a terminal (a log file or a pipe would collect every '\r' frame), once
/// the run has lasted a second (short runs stay quiet), 10 times a second.
class ProgressBar {
 public:
  ProgressBar();
  void operator()(int done, int total);

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
  bool drawn_ = false;
  bool terminal_ = false;
};

/// SIGINT/SIGTERM end a run cleanly after its cycle: the run stops, its files are written (summary, .mat,
/// replay, plots of the cycles run) and mot exits with 128 + the signal. A second signal kills at once (the
/// default action, restored by the first).
void catchStopSignals();
extern std::atomic<bool> g_stop;
extern volatile std::sig_atomic_t g_signal;

/// The --out folder belongs to one run at a time: DIR/.mot.lock, flock'ed for the run's life (the kernel
/// releases it however the process ends) and holding its pid. Two runs into one folder interleaved their CSV
/// rows, both exiting 0.
class OutputLock {
 public:
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

/// One output file or step: a failure is reported (stderr) and counted, and the other outputs still written.
template <class F>
void attemptOutput(const char* what, bool& failed, F&& write) {
  try {
    write();
  } catch (const std::exception& e) {
    std::cerr << "mot: " << what << " not written: " << e.what() << "\n";
    failed = true;
  }
}

/// Where a closed loop streams its log: DIR/<stem>.csv, and DIR/<stem>.mat with --mat (mot/io/run.h).
io::RunOptions runOptions(const ProblemArgs& a, const std::string& base, ProgressBar& bar);
/// The files of a closed loop: the log (streamed by the run) and the joint limits the plots draw. A .mat too
/// large for MATLAB's level-5 format is reported (stderr) and `mat_failed` set; the CSV has every row.
void writeRunFiles(const io::LoadedProblem& p, const io::RunResult& result, const ProblemArgs& a,
                   const std::string& base, std::vector<std::string>& written, bool& mat_failed);
/// The plots of a log kept whole in memory read every row; of a longer one, about as many as the replay's frames.
long long plotEvery(const io::RunResult& result);
/// --html: DIR/<stem>.html, the 3-D replay (mot/io/replay.h), written after the log so that a failure here
/// keeps the log.
void writeReplay(const io::LoadedProblem& p, const ProblemArgs& a, const std::string& base, const char* command,
                 const std::function<std::string(const io::ReplayOptions&)>& make, std::vector<std::string>& written);
/// The plots (unless --no-plot; `every`: every N-th row of the CSV only, so that the plot script's memory stays
/// bounded for a long log), then the list of the files written.
void plotAndList(const ProblemArgs& a, const std::string& base, std::vector<std::string>& written, long long every = 1);
/// --joints names joints of the model: checked before the run, so that a typo costs no run.
void checkJointNames(const io::LoadedProblem& p, const ProblemArgs& a);
/// DIR/<stem of the file>: the base path of every output file.
std::string outputBase(const ProblemArgs& a);

}  // namespace mot::app
