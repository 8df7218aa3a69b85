#pragma once
// Log: a table of numbers (one row per control cycle, named columns) and its two file formats.
//
//   CSV   first line the column names, comma-separated; then one line per row, numbers in %.12g
//         ("inf", "-inf", "nan" for non-finite values, which Python's float() and numpy read).
//   MAT   MATLAB level-5 .mat file (matio): one variable, a 1x1 struct whose fields are the columns, each a
//         rows x 1 double vector. Field names are the column names made valid MATLAB identifiers (characters
//         other than letters, digits and '_' become '_', a leading non-letter gets a 'c_' prefix, at most 63
//         characters, duplicates numbered): `load run.mat; plot(log.t, log.q_LKneeSag)`.
//
// Rows are appended in the loop; the table grows geometrically, as a std::vector does (a log is not part of a
// real-time loop: write it from a copy if that matters).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mot::io {

class Log {
 public:
  Log() = default;
  explicit Log(std::vector<std::string> columns);

  const std::vector<std::string>& columns() const { return columns_; }
  int cols() const { return static_cast<int>(columns_.size()); }
  int rows() const { return cols() ? static_cast<int>(data_.size()) / cols() : 0; }
  /// Index of a column by name (throws, suggesting close names, when unknown).
  int column(const std::string& name) const;
  /// Index of a column by name, −1 when there is none (for optional columns).
  int find(const std::string& name) const;
  double at(int row, int col) const { return data_[static_cast<std::size_t>(row * cols() + col)]; }

  void reserve(int rows) { data_.reserve(static_cast<std::size_t>(rows * cols())); }
  /// A row of cols() values (throws otherwise).
  void append(const Eigen::Ref<const Eigen::VectorXd>& row);

  /// Throws std::runtime_error when the file cannot be written.
  void writeCsv(const std::string& path) const;
  void writeMat(const std::string& path, const std::string& variable = "log") const;

  /// The MATLAB field names writeMat uses, one per column.
  std::vector<std::string> matFieldNames() const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;  // row-major
};

}  // namespace mot::io
