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
// Log: rows appended in memory; the table grows geometrically, as a std::vector does. A closed loop
// (mot/io/run.h) keeps one only while it is small (RunOptions::memory_log_bytes) and streams its rows instead:
//
//   CsvStream     the CSV, row by row as the loop makes them: formatted into a fixed buffer (no allocation per
//                 row once opened), written to the file when the buffer is full, at least every second, and on
//                 close or destruction (so a run that throws keeps every row appended before), byte for byte
//                 the text Log::writeCsv writes. Optionally the same rows as raw doubles (a sidecar file, native
//                 byte order, row-major), from which writeMatFromRaw makes the .mat without the rows in memory:
//                 the .mat then holds exactly the doubles (the CSV's %.12g would round them).
//   DecimatedLog  a bounded in-memory copy for the replay: every stride-th cycle, the stride doubling (every
//                 second kept row dropped) whenever `capacity` rows are kept, and the last row always.
//   MAT limits    a level-5 variable's size is a 32-bit byte count: a log whose struct would exceed it (about
//                 4 GiB of doubles) cannot be one .mat variable; writeMatFromRaw refuses it with MatTooLarge.
#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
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

  void reserve(int rows) { data_.reserve(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols())); }
  /// A row of cols() values (throws otherwise). No allocation within the reserved rows.
  void append(const Eigen::Ref<const Eigen::VectorXd>& row);
  /// Keeps rows 0, 2, 4, … (in place, the capacity kept).
  void dropOddRows();
  /// The values of a row, cols() of them.
  const double* row(int r) const { return data_.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(cols()); }

  /// Throws std::runtime_error when the file cannot be written.
  void writeCsv(const std::string& path) const;
  void writeMat(const std::string& path, const std::string& variable = "log") const;

  /// The MATLAB field names writeMat uses, one per column.
  std::vector<std::string> matFieldNames() const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;  // row-major
};

/// The .mat of a log of `rows` rows could not be written: more than a MATLAB level-5 variable can hold.
class MatTooLarge : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bytes of the level-5 struct variable (after its 8-byte tag) Log::writeMat writes for `rows` rows of these
/// columns; above kMatMaxVariableBytes it cannot be written.
std::uint64_t matVariableBytes(std::uint64_t rows, const std::vector<std::string>& columns,
                               const std::string& variable = "log");
inline constexpr std::uint64_t kMatMaxVariableBytes = 0xFFFFFFFFull;

/// Throws MatTooLarge when `rows` rows of the columns cannot be one level-5 variable (the message names `mat_path`
/// and, when given, `complete`: the file that has every row).
void checkMatSize(std::uint64_t rows, const std::vector<std::string>& columns, const std::string& mat_path,
                  const std::string& variable = "log", const std::string& complete = "");

/// The .mat Log::writeMat would write (the same bytes after the 128-byte header, whose text holds the date),
/// made from a raw file of `rows` rows of columns.size() doubles (CsvStream's sidecar) a block of rows at a
/// time (about 8 MiB in memory). Throws MatTooLarge (naming `complete`, the file that has every row, e.g.
/// the CSV) when the variable cannot be written, std::runtime_error on an I/O error.
void writeMatFromRaw(const std::string& raw_path, const std::vector<std::string>& columns, std::uint64_t rows,
                     const std::string& mat_path, const std::string& variable = "log", const std::string& complete = "");

/// A CSV field as RFC 4180 writes it: quoted (its quotes doubled) when it holds a comma, a quote or a line
/// break, as it is otherwise. Every name MoT writes to a CSV goes through it (a joint may be named `LW,rj1`).
std::string csvField(const std::string& text);

/// The MATLAB field names of the columns (Log::matFieldNames).
std::vector<std::string> matFieldNames(const std::vector<std::string>& columns);

/// A CSV log written as it goes (the format above). Not copyable; movable.
class CsvStream {
 public:
  static constexpr std::size_t kBufferBytes = 1 << 20;  ///< the formatting buffer (larger for very wide rows)
  CsvStream() = default;
  /// Creates `path` and writes the header (throws std::runtime_error when it cannot); `raw_path` non-empty also
  /// streams the rows as doubles there.
  CsvStream(const std::string& path, const std::vector<std::string>& columns, const std::string& raw_path = "");
  CsvStream(CsvStream&&) noexcept;
  CsvStream& operator=(CsvStream&&) noexcept;
  CsvStream(const CsvStream&) = delete;
  CsvStream& operator=(const CsvStream&) = delete;
  /// Flushes and closes (errors are not reported here: call close()).
  ~CsvStream();

  bool isOpen() const { return csv_ != nullptr; }
  /// One row of the columns' width. No allocation; throws std::runtime_error when the file cannot be written.
  void append(const Eigen::Ref<const Eigen::VectorXd>& row);
  /// Writes what is buffered to the files.
  void flush();
  /// Flushes and closes the files; throws std::runtime_error if any write failed.
  void close();
  std::int64_t rows() const { return rows_; }
  const std::string& path() const { return path_; }
  const std::string& rawPath() const { return raw_path_; }

 private:
  void writeOut(std::FILE* f, const char* data, std::size_t n);
  void release() noexcept;
  std::string path_, raw_path_;
  std::FILE* csv_ = nullptr;
  std::FILE* raw_ = nullptr;
  int cols_ = 0;
  std::vector<char> text_;
  std::size_t used_ = 0, row_max_ = 0;
  std::vector<double> raw_buffer_;
  std::size_t raw_used_ = 0;
  std::int64_t rows_ = 0;
  bool failed_ = false;
  std::chrono::steady_clock::time_point last_flush_{};
};

/// A bounded copy of a long log: the rows of cycles 0, s, 2s, … with s = `stride` at first, at most `capacity`
/// of them (each time the copy is full, every second row goes and s doubles), and finish() adds the last row.
/// No allocation after construction.
class DecimatedLog {
 public:
  DecimatedLog() = default;
  DecimatedLog(std::vector<std::string> columns, int capacity, std::int64_t stride);
  /// The row of cycle k (k = 0, 1, 2, … in order).
  void add(std::int64_t k, const Eigen::Ref<const Eigen::VectorXd>& row);
  /// Appends the last row added when it was not kept; the log is then complete.
  void finish();
  const Log& log() const { return log_; }
  Log& log() { return log_; }
  std::int64_t stride() const { return stride_; }

 private:
  Log log_;
  int capacity_ = 0;
  std::int64_t stride_ = 1, last_k_ = -1, last_kept_ = -1;
  Eigen::VectorXd last_;
};

}  // namespace mot::io
