// The `mot` command. Subcommands:
//   mot info MODEL [--srdf SRDF] [--floating-base]   model summary and the time of one model update
//   mot solve FILE.yaml [--solver iHQP|eHQP] [--stack EXPR]
//        one solve at the file's initial configuration; prints JSON (see printSolveJson)
//   mot run FILE.yaml --out DIR [--mat] [--solver ...] [--stack ...] [--joints J1,J2] [--no-plot] [--html]
//        velocity problem: the closed-loop kinematic run of the file's `run` section; writes
//          DIR/<stem>.csv (the log, columns in mot/io/run.h, streamed as the run goes: a failing run keeps its
//          rows so far), DIR/<stem>_joints.csv (limits),
//          DIR/<stem>.mat with --mat (struct `log`), DIR/<stem>_q.png and DIR/<stem>_tasks.png (plots, when
//          /usr/bin/python3 has matplotlib), and prints a one-screen summary; a progress bar on stderr once
//          the run has taken more than a second; with --html, DIR/<stem>.html, the 3-D replay in one
//          self-contained page (mot/io/replay.h; the plots show the --joints).
//        inverse-dynamics problem: the same, on the ideal robot (v += q̈ dt; mot/io/run.h).
//        force problem: one solve; writes DIR/<stem>_wrenches.csv (and .mat with --mat, the one-frame replay
//        with --html) and prints the table.
//   mot sim FILE.yaml --out DIR [--mat] [--solver ...] [--stack ...] [--joints J1,J2] [--no-plot] [--html]
//        velocity or inverse-dynamics problem (torque motors) in MuJoCo's physics (the file's sim and world
//        sections; mot/io/sim_run.h): the same
//        files as mot run (the log has the simulator's columns too) and a summary with falls, slip, lift-off,
//        tracking and the real-time factor. A diverging simulation or a fall stops it, keeping the log.
//   mot schema
//        every task and constraint type a problem file may name, with its keys, as Markdown (mot/io/schema.h;
//        docs/problem_file_types.md is its output)
// share/mot (plot script, replay viewer): see shareDir. Problem files: mot/io/problem_file.h.
// Exit status: 0 success, 1 error (message on stderr; also a --mat too large for a level-5 .mat, after every
// other file is written), 2 usage,
// 3 a solve did not return Optimal, 4 the simulation diverged or the robot fell.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mot/dynamics/inverse_dynamics.h"
#include "mot/io/problem_file.h"
#include "mot/io/replay.h"
#include "mot/io/run.h"
#include "mot/io/schema.h"
#include "mot/io/sim_run.h"
#include "mot/model/model_interface.h"

namespace {

std::filesystem::path shareDir();

int usage(std::ostream& out, int code) {
  out << "usage: mot info MODEL.urdf|MODEL.xml [--srdf FILE.srdf] [--floating-base]\n"
         "       mot solve FILE.yaml [--solver iHQP|eHQP] [--stack EXPR]\n"
         "       mot run FILE.yaml --out DIR [--mat] [--solver iHQP|eHQP] [--stack EXPR] [--joints J1,J2,...] "
         "[--no-plot] [--html]\n"
         "       mot sim FILE.yaml --out DIR [--mat] [--solver iHQP|eHQP] [--stack EXPR] [--joints J1,J2,...] "
         "[--no-plot] [--html]\n"
         "       mot schema            (the problem files' task and constraint types, as Markdown)\n"
         "data files (plot script, replay viewer): "
      << shareDir().string() << "\n";
  return code;
}

double medianUpdateMicroseconds(mot::model::ModelInterface& model) {
  Eigen::VectorXd q(model.nq());
  model.neutral(q);
  std::vector<double> samples;
  for (int i = 0; i < 2000; ++i) {
    q[model.nq() - 1] = 1e-4 * (i % 10);  // a changing state, as in a control loop
    model.setJointPosition(q);
    const auto t0 = std::chrono::steady_clock::now();
    model.update();
    const auto t1 = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
  return samples[samples.size() / 2];
}

int info(int argc, char** argv) {
  if (argc < 1) return usage(std::cerr, 2);
  std::string path = argv[0];
  mot::model::LoadOptions options;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--srdf") && i + 1 < argc) options.srdf_path = argv[++i];
    else if (!std::strcmp(argv[i], "--floating-base")) options.floating_base = true;
    else return usage(std::cerr, 2);
  }
  auto model = mot::model::loadModel(path, options);
  std::cout << "model        " << model->name() << "  (" << path << ")\n"
            << "base         " << (model->isFloatingBase() ? "floating" : "fixed") << "\n"
            << "dofs         " << model->nu() << " actuated" << (model->isFloatingBase() ? " + 6 floating-base" : "")
            << "\n"
            << "nq / nv      " << model->nq() << " / " << model->nv() << "\n"
            << std::setprecision(6) << "total mass   " << model->getMass() << " kg\n";
  Eigen::Vector3d com;
  model->getCOM(com);
  std::cout << "CoM (q0)     " << com.transpose() << " m\n";
  std::cout << "joints       ";
  for (std::size_t i = 0; i < model->jointNames().size(); ++i) std::cout << (i ? " " : "") << model->jointNames()[i];
  std::cout << "\nframes (" << model->linkNames().size() << ")  ";
  for (std::size_t i = 0; i < model->linkNames().size(); ++i) std::cout << (i ? " " : "") << model->linkNames()[i];
  std::cout << "\n";
  if (!model->srdf().groups.empty()) {
    std::cout << "SRDF groups\n";
    for (const auto& g : model->srdf().groups) {
      std::cout << "  " << std::left << std::setw(22) << g.name << std::right;
      for (const auto& c : g.chains) std::cout << " chain " << c.base_link << " -> " << c.tip_link;
      for (const auto& l : g.links) std::cout << " link " << l;
      for (const auto& j : g.joints) std::cout << " joint " << j;
      for (const auto& s : g.subgroups) std::cout << " group " << s;
      std::cout << "\n";
    }
  }
  std::cout << std::setprecision(3) << "model update " << medianUpdateMicroseconds(*model)
            << " us (median of 2000: kinematics + CoM)\n";
  return 0;
}

// ---- mot solve / mot run ----

struct ProblemArgs {
  std::string file, out;
  bool mat = false, plot = true, html = false;
  std::string joints;
  mot::io::LoadOverrides overrides;
};

// Parses FILE and the options shared by solve and run; false on a usage error.
bool parseProblemArgs(int argc, char** argv, bool run, ProblemArgs& a) {
  if (argc < 1) return false;
  a.file = argv[0];
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--solver" && has_value) {
      const std::string v = argv[++i];
      const auto& known = mot::solvers::solverNames();
      if (std::find(known.begin(), known.end(), v) == known.end()) return false;
      a.overrides.solver = v;
    } else if (arg == "--stack" && has_value) {
      a.overrides.stack = argv[++i];
    } else if (run && arg == "--out" && has_value) {
      a.out = argv[++i];
    } else if (run && arg == "--mat") {
      a.mat = true;
    } else if (run && arg == "--html") {
      a.html = true;
    } else if (run && arg == "--no-plot") {
      a.plot = false;
    } else if (run && arg == "--joints" && has_value) {
      a.joints = argv[++i];
    } else {
      return false;
    }
  }
  return !run || !a.out.empty();
}

// JSON numbers: non-finite values are not JSON, so null.
nlohmann::ordered_json number(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); }

// {"file", "model", "problem": "velocity"|"force", "solver", "stack", "status", "n", "solve_time_us",
//  "solution": [...], "levels": [{"level", "tasks", "rows", "cost", "residual", and with iHQP "status", "attained",
//  "active": [{"row", "multiplier"}], "conflict": [row names]}], "constraint_violation",
//  "dropped_collision_pairs": [{"constraint", "links", "distance"}],
//  and for force problems "wrenches": {"<link>": [fx, fy, fz, tx, ty, tz] or null, ...}}
void printSolveJson(const mot::io::LoadedProblem& p, const mot::io::SolveReport& r) {
  nlohmann::ordered_json o;
  o["file"] = p.path();
  o["model"] = p.model().name();
  o["problem"] = p.isForceProblem() ? "force" : p.variablesName();
  o["solver"] = p.solverName();
  o["stack"] = p.stackExpression();
  o["status"] = mot::solvers::toString(r.status);
  o["n"] = r.x.size();
  o["solve_time_us"] = std::round(r.solve_us * 10.0) / 10.0;
  o["solution"] = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < r.x.size(); ++i) o["solution"].push_back(number(r.x[i]));
  o["levels"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.levels.size(); ++i) {
    nlohmann::ordered_json level{{"level", i},
                                 {"tasks", r.levels[i].label},
                                 {"rows", r.levels[i].rows},
                                 {"cost", number(r.levels[i].cost)},
                                 {"residual", number(r.levels[i].residual)}};
    if (i < r.diagnosis.size()) {  // iHQP: what blocks the level, by name
      const auto& d = r.diagnosis[i];
      level["status"] = d.solved ? "Optimal" : (d.status == mot::solvers::Status::Optimal ? "not solved" : mot::solvers::toString(d.status));
      level["attained"] = d.attained;
      level["active"] = nlohmann::ordered_json::array();
      for (const auto& row : d.active) level["active"].push_back({{"row", row.name}, {"multiplier", number(row.multiplier)}});
      level["conflict"] = d.conflict;
    }
    o["levels"].push_back(level);
  }
  o["constraint_violation"] = number(r.violation);
  // SelfCollision's pairs left out at the start (closer than d_s), never silently.
  o["dropped_collision_pairs"] = nlohmann::ordered_json::array();
  for (const auto& d : mot::io::droppedCollisionPairs(p))
    o["dropped_collision_pairs"].push_back({{"constraint", d.constraint}, {"links", d.links}, {"distance", number(d.distance)}});
  if (const auto* contacts = p.contacts()) {
    // A failed first solve has no solution at all: the wrenches are null.
    const bool have_x = r.x.size() == p.layout().n();
    nlohmann::ordered_json wrenches = nlohmann::ordered_json::object();
    for (int i = 0; i < contacts->size(); ++i) {
      nlohmann::ordered_json w = nullptr;
      if (have_x) {
        w = nlohmann::ordered_json::array();
        const int offset = p.layout().offset(mot::wrenchBlock(contacts->linkName(i)));
        for (int k = 0; k < contacts->wrenchSize(); ++k) w.push_back(number(r.x[offset + k]));
      }
      wrenches[contacts->linkName(i)] = w;
    }
    o["wrenches"] = wrenches;
  }
  if (p.isInverseDynamics()) {
    // The actuated joints' torques of the solution (mot/dynamics/inverse_dynamics.h), by joint name.
    nlohmann::ordered_json torques = nullptr;
    if (r.x.size() == p.layout().n()) {
      mot::dynamics::InverseDynamics id(p.model(), *p.contacts());
      const int nv = p.model().nv();
      id.compute(r.x.head(nv), r.x.tail(r.x.size() - nv));
      torques = nlohmann::ordered_json::object();
      const int first = nv - static_cast<int>(id.torques().size());
      for (int i = first; i < nv; ++i) torques[p.model().jointNameOfV(i)] = number(id.torques()[i - first]);
    }
    o["torques"] = torques;
  }
  std::cout << o.dump(2) << "\n";
}

int solve(int argc, char** argv) {
  ProblemArgs a;
  if (!parseProblemArgs(argc, argv, false, a)) return usage(std::cerr, 2);
  auto p = mot::io::loadProblem(a.file, a.overrides);
  const auto report = mot::io::solveOnce(p);
  printSolveJson(p, report);
  return report.status == mot::solvers::Status::Optimal ? 0 : 3;
}

// share/mot (the plotting script, the replay viewer): $MOT_SHARE_DIR; else next to an installed binary
// (<prefix>/bin/mot -> <prefix>/share/mot); else the build tree's copy of the build this binary came from.
std::filesystem::path shareDir() {
  if (const char* env = std::getenv("MOT_SHARE_DIR")) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path() / MOT_BIN_TO_SHARE;
    if (std::filesystem::exists(installed / "plot_run.py")) return installed.lexically_normal();
  }
  return MOT_BUILD_SHARE_DIR;
}

std::string plotScript() {
  if (const char* env = std::getenv("MOT_PLOT_SCRIPT")) return env;
  return (shareDir() / "plot_run.py").string();
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Progress on stderr, drawn only once the run has lasted a second (short runs stay quiet), 10 times a second,
// and only on a terminal: a log file or a pipe would collect every '\r' frame.
class ProgressBar {
 public:
  void operator()(int done, int total) {
    if (!terminal_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) && done < total) return;
    if (!drawn_ && done == total) return;
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    drawn_ = true;
    const int width = 40, filled = static_cast<int>(static_cast<double>(width) * done / total);
    std::fprintf(stderr, "\r[%s%s] %3d%%  cycle %d/%d", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), 100 * done / total, done, total);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
  bool drawn_ = false;
  bool terminal_ = isatty(fileno(stderr)) != 0;
};

// SIGINT or SIGTERM during a closed loop: the cycle running ends, then the run finishes as one that ended
// (summary, .mat, replay, plots of the cycles run) and mot exits with 128 + the signal. A second signal
// kills at once (the default action, restored by the first).
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void onStopSignal(int signal) {
  g_signal = signal;
  g_stop.store(true);
  std::signal(signal, SIG_DFL);
}

void catchStopSignals() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

// The --out folder belongs to one run at a time: DIR/.mot.lock, flock'ed for the run's life (the kernel
// releases it however the process ends) and holding its pid. Two runs into one folder interleaved their CSV
// rows, both exiting 0.
class OutputLock {
 public:
  explicit OutputLock(const std::string& dir) {
    const std::string path = (std::filesystem::path(dir) / ".mot.lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("--out " + dir + ": cannot create " + path + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      char pid[32] = "";
      const ssize_t got = ::pread(fd_, pid, sizeof pid - 1, 0);
      pid[got > 0 ? got : 0] = '\0';
      ::close(fd_);
      fd_ = -1;
      std::string owner(pid);
      owner.erase(std::remove(owner.begin(), owner.end(), '\n'), owner.end());
      throw std::runtime_error("--out " + dir + " is being written by another mot run" +
                               (owner.empty() ? "" : " (pid " + owner + ")") + ": wait for it to end, or choose another --out");
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, pid.data(), pid.size(), 0);
  }
  ~OutputLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

// One output file or step: a failure is reported (stderr) and counted, and the other outputs still written.
template <class F>
void attemptOutput(const char* what, bool& failed, F&& write) {
  try {
    write();
  } catch (const std::exception& e) {
    std::cerr << "mot: " << what << " not written: " << e.what() << "\n";
    failed = true;
  }
}

// Where a closed loop streams its log: DIR/<stem>.csv, and DIR/<stem>.mat with --mat (mot/io/run.h: RunOptions).
mot::io::RunOptions runOptions(const ProblemArgs& a, const std::string& base, ProgressBar& bar) {
  mot::io::RunOptions options;
  options.csv = base + ".csv";
  if (a.mat) options.mat = base + ".mat";
  options.progress = [&bar](int done, int total) { bar(done, total); };
  options.stop = &g_stop;
  return options;
}

// The files of a closed loop: the log (streamed by the run: CSV, .mat with --mat) and the joint limits the
// plots draw. A .mat too large for MATLAB's level-5 format is reported (stderr) and `mat_failed` set; the
// CSV has every row.
void writeRunFiles(const mot::io::LoadedProblem& p, const mot::io::RunResult& result, const ProblemArgs& a,
                   const std::string& base, std::vector<std::string>& written, bool& mat_failed) {
  written.push_back(base + ".csv");
  std::vector<std::string> joint_names;
  const auto joints = mot::io::jointTable(p.model(), joint_names);
  {
    std::FILE* f = std::fopen((base + "_joints.csv").c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + base + "_joints.csv");
    std::fprintf(f, "name,q_index,q_min,q_max,v_max\n");
    for (int r = 0; r < joints.rows(); ++r)
      std::fprintf(f, "%s,%d,%.12g,%.12g,%.12g\n", mot::io::csvField(joint_names[static_cast<std::size_t>(r)]).c_str(),
                   static_cast<int>(joints.at(r, 0)), joints.at(r, 1), joints.at(r, 2), joints.at(r, 3));
    std::fclose(f);
    written.push_back(base + "_joints.csv");
  }
  if (a.mat && result.mat_error.empty()) written.push_back(base + ".mat");
  if (a.mat && !result.mat_error.empty()) {
    mat_failed = true;
    std::cerr << "mot: " << result.mat_error << "\n";
  }
}

// The plots of a log kept whole in memory read every row; of a longer one, about as many as the replay's frames.
long long plotEvery(const mot::io::RunResult& result) {
  if (result.log_complete) return 1;
  return std::max<long long>(1, (result.rows + mot::io::RunOptions::kReplayFrames - 1) / mot::io::RunOptions::kReplayFrames);
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// --html: DIR/<stem>.html, the 3-D replay (mot/io/replay.h), written after the log so that a failure here
// keeps the log.
void writeReplay(const mot::io::LoadedProblem& p, const ProblemArgs& a, const std::string& base, const char* command,
                 const std::function<std::string(const mot::io::ReplayOptions&)>& make, std::vector<std::string>& written) {
  if (!a.html) return;
  mot::io::ReplayOptions options;
  options.title = std::filesystem::path(a.file).stem().string() + " (mot " + command + ", " + p.solverName() + ")";
  options.joints = splitList(a.joints);
  mot::io::writeReplayHtml(base + ".html", make(options), (shareDir() / "viewer").string());
  written.push_back(base + ".html");
}

// `every`: plot every N-th row of the CSV only (a run whose log was too long to keep in memory, so that the plot
// script's memory stays bounded too); 1 reads them all.
void plotAndList(const ProblemArgs& a, const std::string& base, std::vector<std::string>& written, long long every = 1) {
  if (a.plot) {
    const std::string script = plotScript();
    if (!std::filesystem::exists("/usr/bin/python3")) {
      std::cout << "  plots: skipped (no /usr/bin/python3)\n";
    } else if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
      std::cout << "  plots: skipped (/usr/bin/python3 has no matplotlib: apt-get install python3-matplotlib)\n";
    } else if (!std::filesystem::exists(script)) {
      std::cout << "  plots: skipped (plot script not found: " << script << "; set MOT_PLOT_SCRIPT)\n";
    } else {
      std::string command = "/usr/bin/python3 " + shellQuote(script) + " " + shellQuote(base + ".csv");
      if (!a.joints.empty()) command += " --joints " + shellQuote(a.joints);
      if (every > 1) command += " --every " + std::to_string(every);
      command += " >/dev/null";
      if (std::system(command.c_str()) == 0) {
        written.push_back(base + "_q.png");
        written.push_back(base + "_tasks.png");
      } else {
        std::cout << "  plots: the plot script failed (" << command << ")\n";
      }
    }
  }
  std::cout << "  files      ";
  for (const auto& f : written) std::cout << " " << f;
  std::cout << "\n";
}

// --joints names joints of the model: checked before the run, so that a typo costs no run (it was noticed at
// the replay, after it: rc 1 and no page).
void checkJointNames(const mot::io::LoadedProblem& p, const ProblemArgs& a) {
  for (const auto& name : splitList(a.joints)) {
    try {
      (void)p.model().jointIndexQ(name);
    } catch (const std::exception& e) {
      throw std::invalid_argument("--joints: " + std::string(e.what()));
    }
  }
}

int run(int argc, char** argv) {
  ProblemArgs a;
  if (!parseProblemArgs(argc, argv, true, a)) return usage(std::cerr, 2);
  auto p = mot::io::loadProblem(a.file, a.overrides);
  checkJointNames(p, a);
  std::filesystem::create_directories(a.out);
  const OutputLock lock(a.out);
  const std::string stem = std::filesystem::path(a.file).stem().string();
  const std::string base = (std::filesystem::path(a.out) / stem).string();
  std::vector<std::string> written;

  if (p.isForceProblem()) {
    const auto report = mot::io::solveOnce(p);
    const auto& contacts = *p.contacts();
    std::printf("%s: %s, force problem, %s, stack %s: %s (%.1f us)\n", p.path().c_str(), p.model().name().c_str(),
                p.solverName(), p.stackExpression().c_str(), mot::solvers::toString(report.status), report.solve_us);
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
    mot::io::writeWrenchCsv(contacts, report.x, base + "_wrenches.csv");
    written.push_back(base + "_wrenches.csv");
    if (a.mat) {
      mot::io::wrenchTable(contacts, report.x).writeMat(base + "_wrenches.mat", "wrenches");
      written.push_back(base + "_wrenches.mat");
    }
    writeReplay(p, a, base, "run",
                [&](const mot::io::ReplayOptions& o) { return mot::io::replayJsonForce(p, report.x, o); }, written);
    std::printf("  files:");
    for (const auto& f : written) std::printf(" %s", f.c_str());
    std::printf("\n");
    return report.status == mot::solvers::Status::Optimal ? 0 : 3;
  }

  if (!p.run().present)
    std::fprintf(stderr, "mot: %s has no run section: running 1 s at dt = %g s\n", a.file.c_str(), p.run().dt);
  ProgressBar bar;
  catchStopSignals();
  const auto result = mot::io::runClosedLoop(p, runOptions(a, base, bar));
  bool failed = false;
  attemptOutput("the run's files", failed, [&] { writeRunFiles(p, result, a, base, written, failed); });
  std::cout << mot::io::summarize(p, result);
  attemptOutput("the replay", failed, [&] {
    writeReplay(p, a, base, "run", [&](const mot::io::ReplayOptions& o) { return mot::io::replayJson(p, result.log, o); },
                written);
  });
  plotAndList(a, base, written, plotEvery(result));
  if (result.interrupted) return 128 + static_cast<int>(g_signal);
  if (failed) return 1;
  const bool all_optimal = result.status_counts[0] == result.cycles;
  return all_optimal ? 0 : 3;
}

int simulate(int argc, char** argv) {
  ProblemArgs a;
  if (!parseProblemArgs(argc, argv, true, a)) return usage(std::cerr, 2);
  auto p = mot::io::loadProblem(a.file, a.overrides);
  checkJointNames(p, a);
  if (p.isForceProblem())
    throw std::invalid_argument(a.file + ": mot sim needs a velocity or inverse-dynamics problem (this one's x is the "
                                "contact wrenches)");
  std::filesystem::create_directories(a.out);
  const OutputLock lock(a.out);
  const std::string stem = std::filesystem::path(a.file).stem().string();
  const std::string base = (std::filesystem::path(a.out) / stem).string();
  std::vector<std::string> written;
  if (!p.run().present)
    std::fprintf(stderr, "mot: %s has no run section: simulating 1 s at dt = %g s\n", a.file.c_str(), p.run().dt);
  ProgressBar bar;
  catchStopSignals();
  const auto result = mot::io::runSimulation(p, runOptions(a, base, bar));
  bool failed = false;
  attemptOutput("the run's files", failed, [&] { writeRunFiles(p, result.run, a, base, written, failed); });
  std::cout << mot::io::summarizeSimulation(p, result);
  attemptOutput("the replay", failed, [&] {
    writeReplay(p, a, base, "sim",
                [&](mot::io::ReplayOptions o) {
                  o.ground_height = result.ground_height;
                  return mot::io::replayJson(p, result.run.log, o);
                },
                written);
  });
  plotAndList(a, base, written, plotEvery(result.run));
  if (result.run.interrupted) return 128 + static_cast<int>(g_signal);
  if (failed) return 1;
  if (!result.error.empty() || result.fell) return 4;
  return result.run.status_counts[0] == result.run.rows ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(std::cerr, 2);
  const std::string command = argv[1];
  try {
    if (command == "info") return info(argc - 2, argv + 2);
    if (command == "solve") return solve(argc - 2, argv + 2);
    if (command == "run") return run(argc - 2, argv + 2);
    if (command == "sim") return simulate(argc - 2, argv + 2);
    if (command == "schema") {
      if (argc > 2) return usage(std::cerr, 2);
      std::cout << mot::io::schemaMarkdown();
      return 0;
    }
    if (command == "--help" || command == "-h") return usage(std::cout, 0);
    std::cerr << "mot: unknown command '" << command << "'\n";
    return usage(std::cerr, 2);
  } catch (const std::exception& e) {
    std::cerr << "mot: " << e.what() << "\n";
    return 1;
  }
}
