// Runs stream their logs (mot/io/run.h: RunOptions): the CSV as the loop goes, byte for byte what the in-memory
// writer writes; memory bounded whatever the duration (the whole log only below a cap, else a decimated copy);
// a failing run keeps its rows; the .mat from the streamed doubles is the .mat matio writes; the summary from
// the statistics gathered in the loop is the one the whole log gives.
#include <gtest/gtest.h>
#include <matio.h>
#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "io_test_utils.h"
#include "mot/constraints/velocity/collision_damper.h"
#include "mot/io/log_writer.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"

namespace {

using mot::io::testing::writeYaml;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tempPath(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "mot_stream";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

// A cheap fixed-base problem: the Panda's hand moving 10 cm, a posture below, joint limits (a few µs per cycle,
// 35 columns).
std::string pandaYaml(const std::string& name, double duration) {
  std::ostringstream y;
  y << "model:\n  urdf: " << mot::testing::modelPath("panda/panda.urdf")
    << "\n  initial_configuration: {panda_joint2: -0.3, panda_joint4: -2.2, panda_joint6: 1.9}\n"
       "tasks:\n  Hand: {type: Cartesian, link: panda_hand, lambda: 20}\n  Posture: {type: Postural, lambda: 2}\n"
       "constraints:\n  JointLimits: {type: JointLimits}\n"
       "stack: \"Hand / Posture << JointLimits\"\n"
       "run:\n  dt: 0.001\n  duration: " << duration << "\n"
       "  trajectories:\n    - {task: Hand, offset: [0.1, 0.0, -0.05], start: 0.1, duration: 1, profile: minimum_jerk}\n";
  return writeYaml(name, y.str());
}

// Rows of a CSV file (after its header), each checked as wide as the header; the last row's text in `last`.
std::int64_t csvRows(const std::string& path, std::string* last = nullptr) {
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  std::int64_t rows = 0;
  while (std::getline(in, line)) {
    if (std::count(line.begin(), line.end(), ',') + 1 != columns) ADD_FAILURE() << "row " << rows << " is short: " << line;
    ++rows;
    if (last) *last = line;
  }
  return rows;
}

TEST(RunStream, TheStreamedCsvIsTheTextOfTheInMemoryWriter) {
  const std::string yaml = writeYaml("stream_squat.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 0.4"}}));
  auto p = mot::io::loadProblem(yaml);
  mot::io::RunOptions options;
  options.csv = tempPath("streamed.csv");
  const auto r = mot::io::runClosedLoop(p, options);
  ASSERT_TRUE(r.log_complete);
  EXPECT_EQ(r.rows, 401);
  EXPECT_EQ(r.log.rows(), 401);
  EXPECT_EQ(r.csv_path, options.csv);
  r.log.writeCsv(tempPath("in_memory.csv"));
  const std::string streamed = readFile(options.csv), written = readFile(tempPath("in_memory.csv"));
  EXPECT_GT(streamed.size(), 100000u);
  EXPECT_TRUE(streamed == written) << "the streamed CSV differs from Log::writeCsv's";
}

TEST(RunStream, ALongRunKeepsABoundedLogInMemoryAndEveryRowOnDisk) {
  // 300,001 cycles: the whole log (300,001 x columns x 8 bytes) is more than RunOptions::kMemoryLogBytes.
  auto p = mot::io::loadProblem(pandaYaml("stream_long.yaml", 300.0));
  mot::io::RunOptions options;
  options.csv = tempPath("long.csv");
  rusage before{};
  getrusage(RUSAGE_SELF, &before);
  const auto r = mot::io::runClosedLoop(p, options);
  rusage after{};
  getrusage(RUSAGE_SELF, &after);
  const int columns = r.log.cols();
  ASSERT_GT(300001.0 * columns * 8, static_cast<double>(mot::io::RunOptions::kMemoryLogBytes));
  EXPECT_EQ(r.rows, 300001);
  EXPECT_FALSE(r.log_complete);
  // The decimated copy: at most kReplayFrames + 1 rows, cycle 0 first, the last cycle last, evenly spaced.
  EXPECT_LE(r.log.rows(), mot::io::RunOptions::kReplayFrames + 1);
  EXPECT_GE(r.log.rows(), mot::io::RunOptions::kReplayFrames / 2);
  EXPECT_EQ(r.log.at(0, 0), 0.0);
  EXPECT_NEAR(r.log.at(r.log.rows() - 1, 0), 300.0, 1e-9);
  const double step = r.log.at(1, 0) - r.log.at(0, 0);
  for (int k = 1; k + 1 < r.log.rows(); ++k) ASSERT_NEAR(r.log.at(k, 0) - r.log.at(k - 1, 0), step, 1e-9) << k;
  // Memory: the peak RSS grew by far less than the whole log would take (> 64 MiB).
  const double grew_mib = static_cast<double>(after.ru_maxrss - before.ru_maxrss) / 1024.0;
  EXPECT_LT(grew_mib, 32.0) << "peak RSS grew by " << grew_mib << " MiB";
  std::printf("note: %lld rows of %d columns; in memory %d rows; peak RSS grew by %.1f MiB\n", static_cast<long long>(r.rows),
              columns, r.log.rows(), grew_mib);
  // Disk: every row.
  std::string last;
  EXPECT_EQ(csvRows(options.csv, &last), 300001);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), 300.0, 1e-9);
  // The statistics saw every cycle.
  EXPECT_EQ(r.statistics.rows, 300001);
  EXPECT_EQ(r.smoothness.cycles(), 300001);
  EXPECT_EQ(r.status_counts[0] + r.status_counts[1] + r.status_counts[2] + r.status_counts[3] + r.status_counts[4], 300001);
  EXPECT_GT(r.median_us, 0.0);
  EXPECT_LE(r.median_us, r.max_us);
}

TEST(RunStream, ARunThatFailsKeepsTheRowsItWrote) {
  auto p = mot::io::loadProblem(pandaYaml("stream_fail.yaml", 10.0));
  mot::io::RunOptions options;
  options.csv = tempPath("failing.csv");
  options.mat = tempPath("failing.mat");
  options.memory_log_bytes = 0;  // the sidecar of the .mat is streamed too: removed on the failure
  options.progress = [](int done, int) {
    if (done == 1234) throw std::runtime_error("injected failure");
  };
  EXPECT_THROW(mot::io::runClosedLoop(p, options), std::runtime_error);
  std::string last;
  EXPECT_EQ(csvRows(options.csv, &last), 1234);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), 1.233, 1e-12);
  EXPECT_FALSE(std::filesystem::exists(options.mat + ".part"));
}

// The .mat made from the raw doubles (CsvStream's sidecar) is matio's own, byte for byte after the header's
// dated text.
TEST(RunStream, TheMatFromTheStreamedDoublesIsMatiosMat) {
  const std::string yaml = writeYaml("stream_mat.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 0.3"}}));
  auto p = mot::io::loadProblem(yaml);
  const auto r = mot::io::runClosedLoop(p);
  ASSERT_TRUE(r.log_complete);
  r.log.writeMat(tempPath("matio.mat"));
  {
    mot::io::CsvStream stream(tempPath("rows.csv"), r.log.columns(), tempPath("rows.raw"));
    for (int k = 0; k < r.log.rows(); ++k) stream.append(Eigen::Map<const Eigen::VectorXd>(r.log.row(k), r.log.cols()));
    stream.close();
  }
  mot::io::writeMatFromRaw(tempPath("rows.raw"), r.log.columns(), static_cast<std::uint64_t>(r.log.rows()), tempPath("streamed.mat"));
  const std::string a = readFile(tempPath("matio.mat")), b = readFile(tempPath("streamed.mat"));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.substr(0, 20), b.substr(0, 20));      // "MATLAB 5.0 MAT-file,"
  EXPECT_TRUE(a.substr(116) == b.substr(116)) << "the variable differs from matio's";
  EXPECT_EQ(readFile(tempPath("rows.csv")), [&] {
    r.log.writeCsv(tempPath("rows_memory.csv"));
    return readFile(tempPath("rows_memory.csv"));
  }());
  // Other shapes: a long variable name, one column, no row.
  for (const auto& [columns, rows, variable] : std::vector<std::tuple<std::vector<std::string>, int, std::string>>{
           {{"t", "a long column name with spaces", "9x"}, 17, "a_longer_name"}, {{"t"}, 3, "v"}, {{"t", "q"}, 0, "log"}}) {
    mot::io::Log log(columns);
    for (int k = 0; k < rows; ++k) log.append(Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(columns.size()), k, k + 0.5));
    log.writeMat(tempPath("shape_matio.mat"), variable);
    {
      mot::io::CsvStream stream(tempPath("shape.csv"), columns, tempPath("shape.raw"));
      for (int k = 0; k < rows; ++k) stream.append(Eigen::Map<const Eigen::VectorXd>(log.row(k), log.cols()));
    }
    mot::io::writeMatFromRaw(tempPath("shape.raw"), columns, static_cast<std::uint64_t>(rows), tempPath("shape.mat"), variable);
    const std::string x = readFile(tempPath("shape_matio.mat")), y = readFile(tempPath("shape.mat"));
    EXPECT_TRUE(x.size() > 116 && x.substr(116) == y.substr(116)) << variable << ": " << x.size() << " vs " << y.size();
  }
}

// A run whose log is not kept in memory writes its .mat from the sidecar: the doubles of the CSV, unrounded.
TEST(RunStream, ARunBeyondTheMemoryCapWritesItsMatFromTheStream) {
  auto p = mot::io::loadProblem(pandaYaml("stream_mat_run.yaml", 2.0));
  mot::io::RunOptions options;
  options.csv = tempPath("run_mat.csv");
  options.mat = tempPath("run_mat.mat");
  options.memory_log_bytes = 0;
  const auto r = mot::io::runClosedLoop(p, options);
  ASSERT_FALSE(r.log_complete);
  EXPECT_TRUE(r.mat_error.empty()) << r.mat_error;
  EXPECT_FALSE(std::filesystem::exists(options.mat + ".part"));
  mat_t* mat = Mat_Open(options.mat.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  matvar_t* log = Mat_VarRead(mat, "log");
  ASSERT_NE(log, nullptr);
  std::ifstream csv(options.csv);
  std::string header, line;
  std::getline(csv, header);
  std::vector<std::string> names;
  {
    std::stringstream s(header);
    for (std::string n; std::getline(s, n, ',');) names.push_back(n);
  }
  const auto fields = mot::io::matFieldNames(names);
  std::vector<const double*> data;
  for (const auto& f : fields) {
    matvar_t* v = Mat_VarGetStructFieldByName(log, f.c_str(), 0);
    ASSERT_NE(v, nullptr) << f;
    ASSERT_EQ(v->dims[0], 2001u);
    data.push_back(static_cast<const double*>(v->data));
  }
  for (int k = 0; std::getline(csv, line); ++k) {
    std::stringstream s(line);
    std::size_t c = 0;
    for (std::string cell; std::getline(s, cell, ','); ++c) {
      char text[40];
      std::snprintf(text, sizeof text, "%.12g", data[c][k]);
      ASSERT_EQ(cell, text) << names[c] << " row " << k;
    }
  }
  Mat_VarFree(log);
  Mat_Close(mat);
}

TEST(RunStream, AMatTooLargeForLevel5IsRefusedByNameNotTheRun) {
  const std::vector<std::string> columns(200, "x");
  EXPECT_NO_THROW(mot::io::checkMatSize(1000000, columns, "a.mat"));
  try {
    mot::io::checkMatSize(100000000, columns, "run.mat", "log", "run.csv");  // 1.6e11 bytes
    FAIL();
  } catch (const mot::io::MatTooLarge& e) {
    EXPECT_NE(std::string(e.what()).find("run.mat not written"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("level-5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("complete in run.csv"), std::string::npos) << e.what();
  }
  // A run planned beyond that: accepted, its .mat refused up front (no sidecar), the CSV streaming.
  const std::string yaml = writeYaml("stream_huge_mat.yaml", mot::testing::exampleText("squat.yaml", {{"duration: 5", "duration: 1e6"}}));
  auto p = mot::io::loadProblem(yaml);
  mot::io::RunOptions options;
  options.csv = tempPath("huge_mat.csv");
  options.mat = tempPath("huge_mat.mat");
  options.progress = [](int done, int) {
    if (done == 20) throw std::runtime_error("stop");
  };
  EXPECT_THROW(mot::io::runClosedLoop(p, options), std::runtime_error);
  EXPECT_EQ(csvRows(options.csv), 20);
  EXPECT_FALSE(std::filesystem::exists(options.mat + ".part"));
}

TEST(RunStream, TheDecimatedLogKeepsEveryStrideThCycleAndTheLast) {
  mot::io::DecimatedLog d({"k"}, 10, 3);
  for (int k = 0; k < 100; ++k) d.add(k, Eigen::VectorXd::Constant(1, k));
  d.finish();
  // stride 3, then 6, 12: cycles 0, 12, …, 96, and the last, 99.
  EXPECT_EQ(d.stride(), 12);
  ASSERT_EQ(d.log().rows(), 10);
  for (int r = 0; r + 1 < d.log().rows(); ++r) EXPECT_EQ(d.log().at(r, 0), 12.0 * r);
  EXPECT_EQ(d.log().at(9, 0), 99.0);
  mot::io::DecimatedLog e({"k"}, 10, 1);
  for (int k = 0; k < 5; ++k) e.add(k, Eigen::VectorXd::Constant(1, k));
  e.finish();
  EXPECT_EQ(e.log().rows(), 5);  // nothing dropped, the last not repeated
}

TEST(RunStream, TimesAboveTheExactCountUseTheHistogram) {
  mot::io::TimeStats exact(5), binned(mot::io::TimeStats::kExactTimes + 1);
  for (const double us : {5.0, 1.0, 4.0, 2.0, 3.0}) exact.add(us), binned.add(us);
  EXPECT_EQ(exact.median(), 3.0);
  EXPECT_NEAR(binned.median(), 3.0, 3.0 * 1e-3);
  EXPECT_EQ(binned.max(), 5.0);
  EXPECT_EQ(binned.total(), 15.0);
}

// The summary as it was computed before the log streamed: from the whole log at the end (the code of
// summarize() until then, the tables part).
std::string summaryFromTheLog(const mot::io::LoadedProblem& p, const mot::io::RunResult& r) {
  std::ostringstream out;
  char line[256];
  const auto& model = p.model();
  const int last = r.log.rows() - 1;
  const double kInf = std::numeric_limits<double>::infinity();
  out << "  task                       cost (end)      error (end)     error (max)\n";
  for (const auto& name : p.taskNames()) {
    const int cost = r.log.column(name + "_cost");
    double error_end = std::numeric_limits<double>::quiet_NaN(), error_max = error_end;
    if (const int e = r.log.find(name + "_error"); e >= 0) {
      error_end = r.log.at(last, e);
      error_max = 0;
      for (int k = 0; k < r.log.rows(); ++k) error_max = std::max(error_max, r.log.at(k, e));
    }
    std::snprintf(line, sizeof line, "  %-26s %-15.4g %-15.4g %-15.4g\n", name.c_str(), r.log.at(last, cost), error_end, error_max);
    out << line;
  }
  const auto names = mot::io::coordinateNames(model, false);
  const int first = model.isFloatingBase() ? 7 : 0;
  double best = kInf, at_t = 0;
  std::string joint, side;
  for (int k = 0; k < r.log.rows(); ++k)
    for (int i = first; i < model.nq(); ++i) {
      const double qi = r.log.at(k, 1 + i);
      if (std::isfinite(model.qMax()[i]) && model.qMax()[i] - qi < best) {
        best = model.qMax()[i] - qi, joint = names[static_cast<std::size_t>(i)], side = "upper", at_t = r.log.at(k, 0);
      }
      if (std::isfinite(model.qMin()[i]) && qi - model.qMin()[i] < best) {
        best = qi - model.qMin()[i], joint = names[static_cast<std::size_t>(i)], side = "lower", at_t = r.log.at(k, 0);
      }
    }
  if (!joint.empty()) {
    std::snprintf(line, sizeof line, "  joint limits closest approach %.4g (%s) to the %s limit at t = %.3f s%s\n", best,
                  joint.c_str(), side.c_str(), at_t, best < -1e-9 ? "  ** VIOLATED **" : "");
    out << line;
  }
  for (const auto& name : p.constraintNames()) {
    const auto* damper = dynamic_cast<const mot::constraints::velocity::CollisionDamper*>(p.constraint(name).get());
    if (!damper) continue;
    const int c = r.log.column(name + "_distance");
    double closest = kInf, t_closest = 0;
    int penetrating = 0;
    for (int k = 0; k < r.log.rows(); ++k) {
      const double d = r.log.at(k, c);
      if (d < closest) closest = d, t_closest = r.log.at(k, 0);
      penetrating += d < 0;
    }
    std::snprintf(line, sizeof line, "  %s closest approach %.4f m (d_s %.3f) at t = %.3f s, %d cycles penetrating%s\n",
                  name.c_str(), closest, damper->options().d_s, t_closest, penetrating,
                  closest < damper->options().d_s - 1e-4 ? "  ** BELOW d_s **" : "");
    out << line;
  }
  double worst = 0, worst_fallback = 0;  // the solutions', and the failed cycles' fallback's
  const int violation = r.log.column("violation"), fb = r.log.column("fallback");
  for (int k = 0; k < r.log.rows(); ++k) {
    double& w = r.log.at(k, fb) != 0 ? worst_fallback : worst;
    w = std::max(w, r.log.at(k, violation));
  }
  std::snprintf(line, sizeof line, "  largest constraint violation by a solution %.3g\n", worst);
  out << line;
  if (r.fallbacks > 0) {
    int first_failure = -1;
    for (int k = 0; k < r.log.rows() && first_failure < 0; ++k)
      if (r.log.at(k, fb) != 0) first_failure = k;
    std::snprintf(line, sizeof line,
                  "  failed cycles %d, each given the safe fallback (first at t = %.3f s; it keeps the bounds, not "
                  "the general rows: largest violation %.3g)\n",
                  r.fallbacks, r.log.at(first_failure, 0), worst_fallback);
    out << line;
  }
  return out.str();
}

TEST(RunStream, TheSummaryFromTheLoopsStatisticsIsTheOneTheWholeLogGives) {
  // reach_across: SelfCollision distances, fallbacks (the acceleration box against the damper), joint limits.
  for (const auto& [example, edits] : std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>>{
           {"reach_across.yaml", {{"duration: 4", "duration: 2.5"}}}, {"squat.yaml", {{"duration: 5", "duration: 2"}}}}) {
    auto p = mot::io::loadProblem(writeYaml("summary_" + example, mot::testing::exampleText(example, edits)));
    const auto r = mot::io::runClosedLoop(p);
    ASSERT_TRUE(r.log_complete);
    const std::string summary = mot::io::summarize(p, r);
    const std::string tables = summaryFromTheLog(p, r);
    const auto at = summary.find("  task ");
    ASSERT_NE(at, std::string::npos) << summary;
    const auto smooth = summary.find("  smoothness");
    EXPECT_EQ(summary.substr(at, smooth - at), tables) << example;
    if (example == "reach_across.yaml") {
      EXPECT_NE(summary.find("SelfCollision closest approach"), std::string::npos) << summary;
    }
  }
}

TEST(RunStream, SelfCollisionsDroppedPairsAreInTheSummaryAndKeptOnRequest) {
  const std::string wide = "SelfCollision, d_s: 0.08, d_i: 0.20";
  auto p = mot::io::loadProblem(writeYaml("dropped.yaml", mot::testing::exampleText(
                                                              "reach_across.yaml", {{"duration: 4", "duration: 0.01"},
                                                                                    {"SelfCollision, d_s: 0.02, d_i: 0.10", wide}})));
  const auto dropped = mot::io::droppedCollisionPairs(p);
  ASSERT_FALSE(dropped.empty());
  const std::string summary = mot::io::summarize(p, mot::io::runClosedLoop(p));
  EXPECT_NE(summary.find("SelfCollision dropped " + std::to_string(dropped.size()) + " of "), std::string::npos) << summary;
  for (const auto& d : dropped) {
    EXPECT_EQ(d.constraint, "SelfCollision");
    EXPECT_LT(d.distance, 0.08);
    EXPECT_NE(summary.find(d.links), std::string::npos) << d.links;
  }
  // keep: all, or the pairs by name.
  auto kept = mot::io::loadProblem(writeYaml("kept.yaml", mot::testing::exampleText(
                                                             "reach_across.yaml", {{"SelfCollision, d_s: 0.02, d_i: 0.10", wide + ", keep: all"}})));
  EXPECT_TRUE(mot::io::droppedCollisionPairs(kept).empty());
  const auto slash = dropped[0].links.find('/');
  const std::string one = wide + ", keep: [[" + dropped[0].links.substr(0, slash) + ", " + dropped[0].links.substr(slash + 1) + "]]";
  auto named = mot::io::loadProblem(writeYaml("named.yaml", mot::testing::exampleText(
                                                               "reach_across.yaml", {{"SelfCollision, d_s: 0.02, d_i: 0.10", one}})));
  EXPECT_EQ(mot::io::droppedCollisionPairs(named).size() + 1, dropped.size());
  mot::testing::expectInvalidArgument(
      [&] {
        mot::io::loadProblem(writeYaml("badkeep.yaml", mot::testing::exampleText(
                                                           "reach_across.yaml", {{"SelfCollision, d_s: 0.02, d_i: 0.10", wide + ", keep: some"}})));
      },
      "keep is 'all' or a list");
}

}  // namespace
