// The `mot` command: `mot solve` prints valid JSON whose numbers are the C++ solution; `mot run` writes the
// files it lists (CSV with one row per cycle, a .mat readable with matio, PNG plots).
#include <gtest/gtest.h>
#include <matio.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "io_test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"

namespace {

using mot::io::testing::runCommand;
using mot::io::testing::writeYaml;

const std::string kApp = MOT_APP;
const std::string kExamples = std::string(MOT_SOURCE_DIR) + "/examples/";

// A tiny JSON syntax check (RFC 8259 values), enough to prove the output parses.
class JsonChecker {
 public:
  explicit JsonChecker(const std::string& s) : s_(s) {}
  bool valid() {
    skip();
    if (!value()) return false;
    skip();
    return i_ == s_.size();
  }

 private:
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }
  bool string() {
    if (s_[i_] != '"') return false;
    for (++i_; i_ < s_.size(); ++i_) {
      if (s_[i_] == '\\') ++i_;
      else if (s_[i_] == '"') return ++i_, true;
      else if (static_cast<unsigned char>(s_[i_]) < 0x20) return false;
    }
    return false;
  }
  bool number() {
    static const std::regex re(R"(-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?)");
    std::smatch m;
    const std::string rest = s_.substr(i_, 64);
    if (!std::regex_search(rest, m, re, std::regex_constants::match_continuous)) return false;
    i_ += static_cast<std::size_t>(m.length(0));
    return true;
  }
  bool value() {
    skip();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++i_;
      skip();
      if (s_[i_] == close) return ++i_, true;
      for (;;) {
        skip();
        if (c == '{') {
          if (!string()) return false;
          skip();
          if (s_[i_++] != ':') return false;
        }
        if (!value()) return false;
        skip();
        if (s_[i_] == ',') {
          ++i_;
          continue;
        }
        if (s_[i_] == close) return ++i_, true;
        return false;
      }
    }
    if (c == '"') return string();
    if (c == 't') return literal("true");
    if (c == 'f') return literal("false");
    if (c == 'n') return literal("null");
    return number();
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

std::vector<double> numbersOf(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": \\[([^\\]]*)\\]");
  std::smatch m;
  std::vector<double> out;
  if (!std::regex_search(json, m, re)) return out;
  std::stringstream ss(m[1].str());
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stod(item));
  return out;
}

std::string stringOf(const std::string& json, const std::string& key) {
  std::smatch m;
  return std::regex_search(json, m, std::regex("\"" + key + "\": \"([^\"]*)\"")) ? m[1].str() : "";
}

Eigen::VectorXd solveInProcess(const std::string& path) {
  auto p = mot::io::loadProblem(path);
  p.setTime(0.0);  // the references of the run's trajectories at t = 0, as `mot solve` uses
  p.update();
  Eigen::VectorXd x;
  EXPECT_EQ(p.solve(x), mot::solvers::Status::Optimal);
  return x;
}

TEST(MotCommand, SolvePrintsJsonMatchingTheSolution) {
  // two_rocks (non-zero wrenches), and squat with its CoM already 5 cm below the start (non-zero velocities).
  const std::string squat = kExamples + "squat.yaml";
  std::ifstream in(squat);
  std::stringstream text;
  text << in.rdbuf();
  std::string moved = text.str();
  moved.replace(moved.find("../../shared/models/coman/coman_floating_base.urdf"),
                std::string("../../shared/models/coman/coman_floating_base.urdf").size(), "@COMAN@");
  // A ramp that ended before t = 0: at t = 0 the CoM reference is 1 cm below the CoM.
  const std::string ramp = "offset: [0, 0, -0.2], start: 0";
  moved.replace(moved.find(ramp), ramp.size(), "offset: [0, 0, -0.01], start: -4");
  const std::string squat_low = writeYaml("squat_low.yaml", moved);

  for (const std::string& path : {kExamples + "two_rocks.yaml", squat_low}) {
    int status = 0;
    const std::string out = runCommand(kApp + " solve '" + path + "'", status);
    EXPECT_EQ(status, 0) << out;
    EXPECT_TRUE(JsonChecker(out).valid()) << out;
    EXPECT_EQ(stringOf(out, "status"), "Optimal");
    const std::vector<double> solution = numbersOf(out, "solution");
    const Eigen::VectorXd x = solveInProcess(path);
    ASSERT_EQ(static_cast<Eigen::Index>(solution.size()), x.size()) << out;
    EXPECT_GT(x.norm(), 1e-2);
    for (Eigen::Index i = 0; i < x.size(); ++i) EXPECT_NEAR(solution[static_cast<std::size_t>(i)], x[i], 1e-12);
    EXPECT_NE(out.find("\"levels\": ["), std::string::npos);
    EXPECT_NE(out.find("\"solve_time_us\": "), std::string::npos);
  }
  int status = 0;
  const std::string out = runCommand(kApp + " solve '" + kExamples + "two_rocks.yaml'", status);
  const std::vector<double> left = numbersOf(out, "l_sole"), right = numbersOf(out, "r_sole");
  ASSERT_EQ(left.size(), 6u);
  ASSERT_EQ(right.size(), 6u);
  EXPECT_NEAR(left[2] + right[2], 31.4639 * 9.81, 1e-3);  // COMAN's weight
}

TEST(MotCommand, SolveReportsFileErrors) {
  const auto path = writeYaml("cli_error.yaml", "model:\n  urdf: @COMAN@\ntasks:\n  CoM: {type: Com}\nstack: CoM\n");
  int status = 0;
  const std::string out = runCommand(kApp + " solve '" + path + "' 2>&1", status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find(path + ":4:"), std::string::npos) << out;
  EXPECT_NE(out.find("tasks.CoM.type"), std::string::npos) << out;
  EXPECT_NE(out.find("did you mean 'CoM'"), std::string::npos) << out;
}

TEST(MotCommand, RunWritesCsvMatAndPlots) {
  const std::string path = writeYaml("short_squat.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 0.25"}}));
  const std::string out_dir = ::testing::TempDir() + "mot_io_run";
  std::filesystem::remove_all(out_dir);

  int status = 0;
  const std::string out = runCommand(kApp + " run '" + path + "' --out '" + out_dir + "' --mat", status);
  // 0: every solve Optimal; 3: some were not (the run still completes and logs them).
  EXPECT_TRUE(status == 0 || status == 3) << out;
  if (status == 3) std::printf("note: not every solve of the run was Optimal:\n%s", out.c_str());
  EXPECT_NE(out.find("251 cycles"), std::string::npos) << out;

  // CSV: a header and one row per cycle, every row as wide as the header; t = k dt.
  std::ifstream csv(out_dir + "/short_squat.csv");
  ASSERT_TRUE(csv.good());
  std::string header;
  std::getline(csv, header);
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  EXPECT_EQ(header.rfind("t,q_", 0), 0u) << header;
  EXPECT_NE(header.find("CoM_cost"), std::string::npos);
  EXPECT_NE(header.find("JointLimits_margin"), std::string::npos);
  int rows = 0;
  std::string line, last;
  for (; std::getline(csv, line); ++rows) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ',') + 1, columns) << "row " << rows;
    last = line;
  }
  EXPECT_EQ(rows, 251);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), 0.25, 1e-12);
  EXPECT_NE(out.find(out_dir + "/short_squat.csv"), std::string::npos) << out;

  // .mat: struct `log`, one rows x 1 double field per column, read back with matio.
  const std::string mat_path = out_dir + "/short_squat.mat";
  ASSERT_GT(std::filesystem::file_size(mat_path), 0u);
  mat_t* mat = Mat_Open(mat_path.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  matvar_t* log = Mat_VarRead(mat, "log");
  ASSERT_NE(log, nullptr);
  EXPECT_EQ(log->class_type, MAT_C_STRUCT);
  EXPECT_EQ(static_cast<long>(Mat_VarGetNumberOfFields(log)), static_cast<long>(columns));
  matvar_t* t = Mat_VarGetStructFieldByName(log, "t", 0);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->dims[0], 251u);
  const double* tv = static_cast<const double*>(t->data);
  EXPECT_DOUBLE_EQ(tv[0], 0.0);
  EXPECT_NEAR(tv[250], 0.25, 1e-12);
  matvar_t* knee = Mat_VarGetStructFieldByName(log, "q_LKneeSag", 0);
  ASSERT_NE(knee, nullptr);
  EXPECT_DOUBLE_EQ(static_cast<const double*>(knee->data)[0], 1.0);  // examples/squat.yaml: knees at 1 rad
  Mat_VarFree(log);
  Mat_Close(mat);

  // Plots: matplotlib is installed here (python3-matplotlib, scripts/deps.sh).
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0) {
    for (const char* png : {"/short_squat_q.png", "/short_squat_tasks.png"}) {
      ASSERT_TRUE(std::filesystem::exists(out_dir + png)) << out;
      EXPECT_GT(std::filesystem::file_size(out_dir + png), 1000u);
    }
  }
  EXPECT_TRUE(std::filesystem::exists(out_dir + "/short_squat_joints.csv"));
}

TEST(MotCommand, RunOfAForceProblemWritesTheWrenchTable) {
  const std::string out_dir = ::testing::TempDir() + "mot_io_force";
  std::filesystem::remove_all(out_dir);
  int status = 0;
  const std::string out = runCommand(kApp + " run '" + kExamples + "two_rocks.yaml' --out '" + out_dir + "' --mat", status);
  EXPECT_EQ(status, 0) << out;
  std::ifstream csv(out_dir + "/two_rocks_wrenches.csv");
  ASSERT_TRUE(csv.good());
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("contact,link,fx,fy,fz,tx,ty,tz,fx_local", 0), 0u);
  EXPECT_EQ(lines[1].rfind("0,l_sole,", 0), 0u);
  EXPECT_EQ(lines[2].rfind("1,r_sole,", 0), 0u);
  EXPECT_GT(std::filesystem::file_size(out_dir + "/two_rocks_wrenches.mat"), 0u);
}

}  // namespace

TEST(MotCommand, SimWritesTheLogWithTheSimulatorsColumns) {
  const std::string yaml = mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 0.2"}});
  const std::string path = writeYaml("short_sim.yaml", yaml);
  const std::string out_dir = ::testing::TempDir() + "mot_io_sim";
  std::filesystem::remove_all(out_dir);
  int status = 0;
  const std::string out = runCommand(kApp + " sim '" + path + "' --out '" + out_dir + "' --no-plot", status);
  EXPECT_EQ(status, 0) << out;
  for (const char* part : {"velocity problem in MuJoCo", "201 of 201 cycles", "fall        none", "contact     l_sole",
                           "tracking    worst", "real time", "smoothness"})
    EXPECT_NE(out.find(part), std::string::npos) << part << "\n" << out;
  std::ifstream csv(out_dir + "/short_sim.csv");
  ASSERT_TRUE(csv.good());
  std::string header;
  std::getline(csv, header);
  for (const char* column : {"qref_LKneeSag", "tau_LKneeSag", "l_sole_fz", "r_sole_tz", "l_sole_contact", "l_sole_slip_mm",
                             "sim_us", "fallback", "LWrist_error"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 201);

  // A diverging simulation: exit status 4, the reason on stdout, and the log written up to there.
  std::string fragile = yaml;
  fragile.replace(fragile.find("  substeps: 2"), 13, "  substeps: 2\n  max_velocity: 1.0e-3");
  const std::string bad = writeYaml("fragile_sim.yaml", fragile);
  const std::string out2 = runCommand(kApp + " sim '" + bad + "' --out '" + out_dir + "' --no-plot", status);
  EXPECT_EQ(status, 4) << out2;
  EXPECT_NE(out2.find("STOPPED: simulation diverged at t = "), std::string::npos) << out2;
  std::ifstream csv2(out_dir + "/fragile_sim.csv");
  ASSERT_TRUE(csv2.good());
  int rows2 = -1;
  for (std::string line; std::getline(csv2, line);) ++rows2;
  EXPECT_GT(rows2, 0);
  EXPECT_LT(rows2, 201);
  // A force problem is refused by name.
  const std::string out3 = runCommand(kApp + " sim '" + kExamples + "two_rocks.yaml' --out '" + out_dir + "' 2>&1", status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out3.find("needs a velocity or inverse-dynamics problem"), std::string::npos) << out3;
}

// A failed FIRST solve leaves no solution: the reports say so instead of reading wrenches out of range (a
// regression: `regularization: 0` on the two rocks segfaulted `mot solve`). λ = 0 is now solved (the QP's
// factor gets its least curvature ε, qp/settings.h), so the first solve is made to fail by an iteration cap.
TEST(MotCommand, AFailedFirstSolveIsReportedWithoutASolution) {
  for (const char* lambda : {"0", "-0.0", "1e-300"}) {
    const std::string path = writeYaml(
        "rocks_lambda.yaml", mot::testing::exampleText("two_rocks.yaml", {{"regularization: 1e-12", std::string("regularization: ") + lambda}}));
    int status = 0;
    const std::string out = runCommand(kApp + " solve '" + path + "'", status);
    EXPECT_EQ(status, 0) << lambda << "\n" << out;
    EXPECT_EQ(stringOf(out, "status"), "Optimal") << out;
  }
  const std::string path = writeYaml(
      "rocks_capped.yaml", mot::testing::exampleText("two_rocks.yaml", {{"regularization: 1e-12", "regularization: 1e-12, max_iterations: 1"}}));
  int status = 0;
  const std::string out = runCommand(kApp + " solve '" + path + "'", status);
  EXPECT_EQ(status, 3) << out;
  EXPECT_TRUE(JsonChecker(out).valid()) << out;
  EXPECT_EQ(stringOf(out, "status"), "IterationLimit") << out;
  EXPECT_NE(out.find("\"l_sole\": null"), std::string::npos) << out;
  const std::string run = runCommand(kApp + " run '" + path + "' --out '" + ::testing::TempDir() + "rocks_capped'", status);
  EXPECT_EQ(status, 3) << run;
  EXPECT_NE(run.find("no solution: the first solve failed"), std::string::npos) << run;
}

namespace {
// Splits one CSV line as RFC 4180 reads it (quoted fields, doubled quotes).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}
}  // namespace

// A joint named with a comma or a quote keeps its CSV columns whole (they were split: the header broke), and a
// mistyped --joints is refused before the run starts (it was found at the replay, after the run: rc 1, no page).
TEST(MotCommand, CsvNamesAreQuotedAndJointNamesCheckedFirst) {
  const std::string urdf = mot::testing::writeTempFile("comma_arm.urdf", R"(<robot name="arm">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tip"><inertial><origin xyz="0 0 0.2"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="end"><inertial><origin xyz="0 0 0.2"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="LW,rj1" type="revolute"><parent link="base"/><child link="tip"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="say &quot;hi&quot;" type="revolute"><parent link="tip"/><child link="end"/><origin xyz="0 0 0.4"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
</robot>
)");
  const std::string path = writeYaml("comma_arm.yaml", "model:\n  urdf: " + urdf + R"(
tasks:
  Posture: {type: Postural, lambda: 5}
stack: "Posture"
run: {dt: 0.01, duration: 0.05}
)");
  const std::string out_dir = ::testing::TempDir() + "mot_io_comma";
  std::filesystem::remove_all(out_dir);
  int status = 0;
  const std::string out = runCommand(kApp + " run '" + path + "' --out '" + out_dir + "' --no-plot", status);
  ASSERT_EQ(status, 0) << out;
  std::ifstream csv(out_dir + "/comma_arm.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  const auto names = csvFields(header);
  EXPECT_EQ(names.size(), csvFields(row).size()) << header << "\n" << row;
  EXPECT_NE(std::find(names.begin(), names.end(), "q_LW,rj1"), names.end()) << header;
  EXPECT_NE(std::find(names.begin(), names.end(), "q_say \"hi\""), names.end()) << header;
  std::ifstream joints(out_dir + "/comma_arm_joints.csv");
  std::getline(joints, header);
  std::getline(joints, row);
  ASSERT_EQ(csvFields(row).size(), 5u) << row;
  EXPECT_EQ(csvFields(row)[0], "q_LW,rj1");

  std::filesystem::remove_all(out_dir);
  const std::string typo = runCommand(kApp + " run '" + path + "' --out '" + out_dir + "' --no-plot --html --joints tpi 2>&1", status);
  EXPECT_EQ(status, 1) << typo;
  EXPECT_NE(typo.find("--joints"), std::string::npos) << typo;
  EXPECT_EQ(typo.find("cycles"), std::string::npos) << "the run started:\n" << typo;
  EXPECT_FALSE(std::filesystem::exists(out_dir + "/comma_arm.csv"));
}

// An --out folder is one run's: a second run into it is refused while the first writes. SIGTERM ends the first
// after its cycle, with the summary, the .mat and the replay of what it ran (it left a .mat.part, no summary
// and no replay), and rc 128 + 15.
TEST(MotCommand, AnOutFolderIsLockedAndASignalEndsTheRunWithItsFiles) {
  const std::string path = writeYaml("long_squat.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 600"}}));
  const std::string out_dir = ::testing::TempDir() + "mot_io_lock";
  std::filesystem::remove_all(out_dir);
  FILE* first = popen((kApp + " run '" + path + "' --out '" + out_dir + "' --mat --no-plot --html 2>&1").c_str(), "r");
  ASSERT_NE(first, nullptr);
  // Wait for the first run's rows (up to 60 s), then read its pid from the lock.
  const std::string csv = out_dir + "/long_squat.csv";
  for (int i = 0; i < 600 && !(std::filesystem::exists(csv) && std::filesystem::file_size(csv) > 100000); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::string pid;
  std::ifstream(out_dir + "/.mot.lock") >> pid;
  ASSERT_FALSE(pid.empty());

  int status = 0;
  const std::string second = runCommand(kApp + " run '" + path + "' --out '" + out_dir + "' --no-plot 2>&1", status);
  EXPECT_EQ(status, 1) << second;
  EXPECT_NE(second.find("is being written by another mot run (pid " + pid + ")"), std::string::npos) << second;

  ASSERT_EQ(::kill(std::stoi(pid), SIGTERM), 0);
  std::string out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, first)) > 0;) out.append(buffer, n);
  const int rc = pclose(first);
  ASSERT_TRUE(WIFEXITED(rc)) << out;
  EXPECT_EQ(WEXITSTATUS(rc), 128 + SIGTERM) << out;
  EXPECT_NE(out.find("** INTERRUPTED after "), std::string::npos) << out;
  EXPECT_NE(out.find("statuses"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(out_dir + "/long_squat.mat")) << out;
  EXPECT_FALSE(std::filesystem::exists(out_dir + "/long_squat.mat.part")) << out;
  EXPECT_TRUE(std::filesystem::exists(out_dir + "/long_squat.html")) << out;
  EXPECT_TRUE(std::filesystem::exists(out_dir + "/long_squat_joints.csv")) << out;

  // The lock went with the process: the folder takes a new run.
  const std::string again = runCommand(kApp + " run '" + writeYaml("short.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 0.05"}})) +
                                           "' --out '" + out_dir + "' --no-plot 2>&1", status);
  EXPECT_EQ(status, 0) << again;
}

// A .mat that cannot be written (here a folder is in its place) is reported; the summary and the other files stay.
TEST(MotCommand, AFailedOutputKeepsTheOthers) {
  const std::string path = writeYaml("blocked_mat.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 0.05"}}));
  const std::string out_dir = ::testing::TempDir() + "mot_io_blocked";
  std::filesystem::remove_all(out_dir);
  std::filesystem::create_directories(out_dir + "/blocked_mat.mat");
  int status = 0;
  const std::string out = runCommand(kApp + " run '" + path + "' --out '" + out_dir + "' --mat --no-plot 2>&1", status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("blocked_mat.mat"), std::string::npos) << out;
  EXPECT_NE(out.find("statuses"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(out_dir + "/blocked_mat_joints.csv")) << out;
  EXPECT_TRUE(std::filesystem::exists(out_dir + "/blocked_mat.csv")) << out;
}

// eHQP ignores inequalities: every front end says so, once, and names what it ignores. The squat's
// JointLimits, VelocityLimits and AccelerationLimits are bounds on every velocity coordinate.
TEST(MotCommand, EhqpOnAProblemWithInequalitiesSaysItIgnoresThem) {
  int status = 0;
  const std::string out = runCommand(kApp + " solve '" + kExamples + "squat.yaml' --solver eHQP 2>&1", status);
  EXPECT_EQ(status, 0) << out;
  const std::string text = "MoT warning: eHQP ignores this problem's";
  ASSERT_NE(out.find(text), std::string::npos) << out;
  EXPECT_EQ(out.find(text), out.rfind(text)) << "said more than once:\n" << out;
  EXPECT_NE(out.find("variable bounds"), std::string::npos) << out;
  const std::string quiet = runCommand(kApp + " solve '" + kExamples + "squat.yaml' 2>&1", status);
  EXPECT_EQ(quiet.find("eHQP ignores"), std::string::npos) << quiet;  // iHQP honours them
}

// The progress bar is for a terminal: a run whose stderr is a pipe or a log gets no '\r' frames, however long.
TEST(MotCommand, NoProgressBarFramesOutsideATerminal) {
  // 30,000 cycles: several seconds, well past the one second after which a terminal gets the bar.
  const std::string path = writeYaml("progress_squat.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 30"}}));
  const std::string out_dir = ::testing::TempDir() + "mot_io_progress";
  int status = 0;
  const std::string out = runCommand(kApp + " run '" + path + "' --out '" + out_dir + "' --no-plot 2>&1", status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos) << out;
  EXPECT_EQ(out.find("cycle 1"), std::string::npos) << out;
}

// The command line (CLI11): --version, a help per command, and every usage error names the bad option and
// what it accepts, rc 2.
TEST(MotCommand, UsageErrorsNameTheOptionAndTheValidValues) {
  int status = 0;
  std::string out = runCommand(kApp + " --version 2>&1", status);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(out.rfind("mot ", 0), 0u) << out;
  for (const char* command : {"info", "solve", "run", "sim", "schema"}) {
    out = runCommand(kApp + " " + command + " --help 2>&1", status);
    EXPECT_EQ(status, 0) << command;
    EXPECT_NE(out.find(std::string("Usage: mot ") + command), std::string::npos) << out;
  }
  out = runCommand(kApp + " run --help 2>&1", status);
  EXPECT_NE(out.find("--out"), std::string::npos) << out;
  EXPECT_NE(out.find("--joints"), std::string::npos) << out;

  const std::string squat = "'" + kExamples + "squat.yaml'";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {" solve " + squat + " --solver ihqp", {"--solver", "unknown solver 'ihqp'", "did you mean 'iHQP'", "iHQP, eHQP"}},
      {" run " + squat, {"--out is required"}},
      {" run " + squat + " --out", {"--out", "missing"}},
      {" run " + squat + " --out /tmp/x --bogus", {"--bogus"}},
      {" solve '" + kExamples + "squatt.yaml'", {"unknown file 'squatt.yaml'", "did you mean 'squat.yaml'"}},
      {" info '" + mot::testing::modelPath("panda/pand.urdf") + "'", {"did you mean 'panda.urdf'"}},
      {" sovle " + squat, {"unknown command 'sovle'", "did you mean 'solve'"}},
      {"", {"Usage: mot"}},
  };
  for (const auto& [args, expected] : cases) {
    out = runCommand(kApp + args + " 2>&1", status);
    EXPECT_EQ(status, 2) << args << "\n" << out;
    for (const auto& text : expected) EXPECT_NE(out.find(text), std::string::npos) << args << "\n" << out;
  }
}

// The log names a coordinate as the model does (qNames, vNames): the floating base is q_base_x … q_base_qz
// and v_base_x … v_base_wz, as the README says, not q_<free joint>_0 … _6.
TEST(MotCommand, LogColumnsNameCoordinatesLikeTheModel) {
  auto p = mot::io::loadProblem(kExamples + "squat.yaml");
  const auto q = mot::io::coordinateNames(p.model(), false), v = mot::io::coordinateNames(p.model(), true);
  ASSERT_EQ(q.size(), p.model().qNames().size());
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_EQ(q[i], "q_" + p.model().qNames()[i]);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i], "v_" + p.model().vNames()[i]);
  EXPECT_EQ(q[0], "q_base_x");
  EXPECT_EQ(q[6], "q_base_qz");
  EXPECT_EQ(v[5], "v_base_wz");
  const auto r = mot::io::runClosedLoop(p);
  EXPECT_GE(r.log.column("q_base_z"), 0);
  EXPECT_GE(r.log.column("v_base_wx"), 0);
}
