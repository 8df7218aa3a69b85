#include "outputs.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace mot::app {
namespace {

std::string plotScript() {
  if (const char* env = std::getenv("MOT_PLOT_SCRIPT")) return env;
  return (shareDir() / "plot_run.py").string();
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

extern "C" void onStopSignal(int signal) {
  g_signal = signal;
  g_stop.store(true);
  std::signal(signal, SIG_DFL);
}

}  // namespace

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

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

ProgressBar::ProgressBar() : terminal_(isatty(fileno(stderr)) != 0) {}

void ProgressBar::operator()(int done, int total) {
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

void catchStopSignals() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

OutputLock::OutputLock(const std::string& dir) {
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

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

io::RunOptions runOptions(const ProblemArgs& a, const std::string& base, ProgressBar& bar) {
  io::RunOptions options;
  options.csv = base + ".csv";
  if (a.mat) options.mat = base + ".mat";
  options.progress = [&bar](int done, int total) { bar(done, total); };
  options.stop = &g_stop;
  return options;
}

void writeRunFiles(const io::LoadedProblem& p, const io::RunResult& result, const ProblemArgs& a,
                   const std::string& base, std::vector<std::string>& written, bool& mat_failed) {
  written.push_back(base + ".csv");
  std::vector<std::string> joint_names;
  const auto joints = io::jointTable(p.model(), joint_names);
  {
    std::FILE* f = std::fopen((base + "_joints.csv").c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + base + "_joints.csv");
    std::fprintf(f, "name,q_index,q_min,q_max,v_max\n");
    for (int r = 0; r < joints.rows(); ++r)
      std::fprintf(f, "%s,%d,%.12g,%.12g,%.12g\n", io::csvField(joint_names[static_cast<std::size_t>(r)]).c_str(),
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

long long plotEvery(const io::RunResult& result) {
  if (result.log_complete) return 1;
  return std::max<long long>(1, (result.rows + io::RunOptions::kReplayFrames - 1) / io::RunOptions::kReplayFrames);
}

void writeReplay(const io::LoadedProblem& p, const ProblemArgs& a, const std::string& base, const char* command,
                 const std::function<std::string(const io::ReplayOptions&)>& make, std::vector<std::string>& written) {
  if (!a.html) return;
  io::ReplayOptions options;
  options.title = std::filesystem::path(a.file).stem().string() + " (mot " + command + ", " + p.solverName() + ")";
  options.joints = splitList(a.joints);
  io::writeReplayHtml(base + ".html", make(options), (shareDir() / "viewer").string());
  written.push_back(base + ".html");
}

void plotAndList(const ProblemArgs& a, const std::string& base, std::vector<std::string>& written, long long every) {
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

void checkJointNames(const io::LoadedProblem& p, const ProblemArgs& a) {
  for (const auto& name : splitList(a.joints)) {
    try {
      (void)p.model().jointIndexQ(name);
    } catch (const std::exception& e) {
      throw std::invalid_argument("--joints: " + std::string(e.what()));
    }
  }
}

std::string outputBase(const ProblemArgs& a) {
  return (std::filesystem::path(a.out) / std::filesystem::path(a.file).stem()).string();
}

}  // namespace mot::app
