#pragma once
// Where a closed loop's rows go (mot run, mot sim): the streamed CSV, the whole log in memory while it is small
// or a decimated copy, the summary's statistics, and at the end the .mat (mot/io/run.h: RunOptions). Private to
// src/io. append() does not allocate.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mot/io/log_writer.h"
#include "mot/io/run.h"

namespace mot::io::detail {

class RunRecorder {
 public:
  /// Opens the CSV (and the .mat's sidecar), reserves the in-memory log: `result`'s log, rows, statistics.
  RunRecorder(const LoadedProblem& p, const std::vector<std::string>& columns, int cycles, const RunOptions& options,
              RunResult& result);
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;
  /// Without finish() (the run threw): the CSV flushed and closed with every row appended, the sidecar removed.
  ~RunRecorder();

  /// The row of cycle k (k = 0, 1, … in order).
  void append(std::int64_t k, const Eigen::VectorXd& row);
  /// Closes the CSV (throws on a write error), completes the decimated log, writes the .mat (MatTooLarge goes to
  /// result.mat_error).
  void finish();

 private:
  RunResult& r_;
  const RunOptions& o_;
  std::vector<std::string> columns_;
  CsvStream csv_;
  DecimatedLog decimated_;
  std::string raw_;
  bool finished_ = false;
};

}  // namespace mot::io::detail
