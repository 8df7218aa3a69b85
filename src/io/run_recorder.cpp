#include "run_recorder.h"

#include <cmath>
#include <filesystem>

namespace mot::io::detail {

RunRecorder::RunRecorder(const LoadedProblem& p, const std::vector<std::string>& columns, int cycles,
                         const RunOptions& o, RunResult& r)
    : r_(r), o_(o), columns_(columns) {
  r.levels = stack::LevelWatch(p.autoStack(), &p.solver());
  const std::size_t row_bytes = columns.size() * sizeof(double);
  r.log_complete = static_cast<double>(cycles) * static_cast<double>(row_bytes) <= static_cast<double>(o.memory_log_bytes);
  if (r.log_complete) {
    r.log = Log(columns);
    r.log.reserve(cycles);
  } else {
    // The replay's default 50 frames per second to start with.
    const auto stride = std::max<std::int64_t>(1, std::llround(0.02 / p.run().dt));
    decimated_ = DecimatedLog(columns, RunOptions::kReplayFrames, stride);
  }
  r.statistics = RunStatistics(p, columns);
  r.rows = 0;
  if (!o.mat.empty() && !r.log_complete) {
    if (o.csv.empty())
      r.mat_error = o.mat + " not written: the log is too long to keep in memory and no CSV streams it";
    else if (matVariableBytes(static_cast<std::uint64_t>(cycles), columns) > kMatMaxVariableBytes) {
      try {
        checkMatSize(static_cast<std::uint64_t>(cycles), columns, o.mat, "log", o.csv);
      } catch (const MatTooLarge& e) {
        r.mat_error = e.what();
      }
    } else {
      raw_ = o.mat + ".part";
    }
  }
  if (!o.csv.empty()) {
    csv_ = CsvStream(o.csv, columns, raw_);
    r.csv_path = o.csv;
  }
}

RunRecorder::~RunRecorder() {
  if (finished_) return;
  try {
    csv_.close();
  } catch (...) {
  }
  if (!raw_.empty()) {
    std::error_code ec;
    std::filesystem::remove(raw_, ec);
  }
}

void RunRecorder::append(std::int64_t k, const Eigen::VectorXd& row) {
  if (csv_.isOpen()) csv_.append(row);
  if (r_.log_complete) r_.log.append(row);
  else decimated_.add(k, row);
  r_.statistics.add(row);
  ++r_.rows;
}

void RunRecorder::finish() {
  finished_ = true;
  struct RemoveRaw {
    const std::string& path;
    ~RemoveRaw() {
      std::error_code ec;
      if (!path.empty()) std::filesystem::remove(path, ec);
    }
  } remove_raw{raw_};
  csv_.close();
  if (!r_.log_complete) {
    decimated_.finish();
    r_.log = std::move(decimated_.log());
  }
  if (o_.mat.empty() || !r_.mat_error.empty()) return;
  try {
    if (r_.log_complete) r_.log.writeMat(o_.mat, "log");
    else writeMatFromRaw(raw_, columns_, static_cast<std::uint64_t>(r_.rows), o_.mat, "log", o_.csv);
  } catch (const std::exception& e) {  // too large, or an I/O error: reported, and the other files still written
    r_.mat_error = e.what();
  }
}

}  // namespace mot::io::detail
