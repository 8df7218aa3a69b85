// The log's streaming parts allocate nothing per row once built (mot/io/log_writer.h, mot/io/run.h): the CSV
// sink (and its .mat sidecar), the decimated copy, the summary's statistics and the times.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/alloc_counter.h"
#include "mot/io/log_writer.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"

namespace {

TEST(LogStreamNoAlloc, CsvStreamDecimatedLogStatisticsAndTimes) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/squat.yaml");
  std::vector<std::string> columns{"t"};
  for (const auto& n : mot::io::coordinateNames(p.model(), false)) columns.push_back(n);
  for (const auto& name : p.taskNames()) columns.push_back(name + "_cost");
  for (const char* c : {"violation", "fallback", "x"}) columns.push_back(c);
  const std::string dir = ::testing::TempDir() + "mot_no_alloc_stream";
  std::filesystem::create_directories(dir);
  mot::io::CsvStream csv(dir + "/log.csv", columns, dir + "/log.raw");
  mot::io::DecimatedLog decimated(columns, 1000, 20);
  mot::io::RunStatistics statistics(p, columns);
  mot::io::TimeStats exact(100000), binned(mot::io::TimeStats::kExactTimes + 1);
  Eigen::VectorXd row = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(columns.size()));
  row.segment(1, p.model().nq()) = p.initialConfiguration();
  auto cycle = [&](int k) {
    row[0] = k * 1e-3;
    row[row.size() - 1] = k % 3 ? std::nan("") : -1.5e-300 * k;
    row[row.size() - 2] = k % 7 == 0;
    csv.append(row);
    decimated.add(k, row);
    statistics.add(row);
    exact.add(1.0 + k % 13);
    binned.add(1.0 + k % 13);
  };
  for (int k = 0; k < 10; ++k) cycle(k);
  mot::testing::AllocationCounter counter;
  for (int k = 10; k < 100000; ++k) cycle(k);  // the CSV buffer flushed several times, the copy decimated 6 times
  csv.flush();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(decimated.stride(), 20);
}

}  // namespace
