#include "mot/io/log_writer.h"

#include <algorithm>

#include <matio.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>
#include <utility>

#include "mot/common/names.h"

namespace mot::io {

Log::Log(std::vector<std::string> columns) : columns_(std::move(columns)) {}

int Log::column(const std::string& name) const { return findNameOrThrow(name, columns_, "log column"); }

int Log::find(const std::string& name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  return it == columns_.end() ? -1 : static_cast<int>(it - columns_.begin());
}

void Log::append(const Eigen::Ref<const Eigen::VectorXd>& row) {
  if (row.size() != cols())
    throw std::invalid_argument("Log::append: a row of " + std::to_string(row.size()) + " values for " +
                                std::to_string(cols()) + " columns");
  data_.insert(data_.end(), row.data(), row.data() + row.size());
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void Log::writeCsv(const std::string& path) const {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error("cannot write " + path);
  for (int c = 0; c < cols(); ++c) std::fprintf(f.get(), "%s%s", c ? "," : "", csvField(columns_[static_cast<std::size_t>(c)]).c_str());
  std::fputc('\n', f.get());
  for (int r = 0; r < rows(); ++r) {
    for (int c = 0; c < cols(); ++c) std::fprintf(f.get(), c ? ",%.12g" : "%.12g", at(r, c));
    std::fputc('\n', f.get());
  }
  if (std::ferror(f.get())) throw std::runtime_error("error while writing " + path);
}

void Log::dropOddRows() {
  const std::size_t c = static_cast<std::size_t>(cols()), n = static_cast<std::size_t>(rows());
  std::size_t kept = 0;
  for (std::size_t r = 0; r < n; r += 2, ++kept)
    if (kept != r) std::copy_n(data_.begin() + static_cast<std::ptrdiff_t>(r * c), c, data_.begin() + static_cast<std::ptrdiff_t>(kept * c));
  data_.resize(kept * c);
}

std::vector<std::string> Log::matFieldNames() const { return io::matFieldNames(columns_); }

std::vector<std::string> matFieldNames(const std::vector<std::string>& columns) {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (const auto& name : columns) {
    std::string field;
    for (const char ch : name) field += std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' ? ch : '_';
    if (field.empty() || !std::isalpha(static_cast<unsigned char>(field[0]))) field = "c_" + field;
    if (field.size() > 63) field.resize(63);
    std::string unique = field;
    for (int k = 2; used.count(unique); ++k) {
      const std::string suffix = "_" + std::to_string(k);
      unique = field.substr(0, 63 - suffix.size()) + suffix;
    }
    used.insert(unique);
    out.push_back(unique);
  }
  return out;
}

void Log::writeMat(const std::string& path, const std::string& variable) const {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  if (!mat) throw std::runtime_error("cannot write " + path);
  const std::vector<std::string> fields = matFieldNames();
  std::vector<const char*> field_ptrs;
  for (const auto& f : fields) field_ptrs.push_back(f.c_str());
  size_t struct_dims[2] = {1, 1};
  matvar_t* s = Mat_VarCreateStruct(variable.c_str(), 2, struct_dims, field_ptrs.data(),
                                    static_cast<unsigned>(field_ptrs.size()));
  if (!s) {
    Mat_Close(mat);
    throw std::runtime_error("matio: cannot create the struct of " + path);
  }
  std::vector<double> column(static_cast<std::size_t>(rows()));
  for (int c = 0; c < cols(); ++c) {
    for (int r = 0; r < rows(); ++r) column[static_cast<std::size_t>(r)] = at(r, c);
    size_t dims[2] = {static_cast<size_t>(rows()), 1};
    // Flag 0: matio copies the data, so one scratch column serves every field.
    matvar_t* field = Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, column.data(), 0);
    Mat_VarSetStructFieldByIndex(s, static_cast<size_t>(c), 0, field);
  }
  const int rc = Mat_VarWrite(mat, s, MAT_COMPRESSION_NONE);
  Mat_VarFree(s);
  Mat_Close(mat);
  if (rc != 0) throw std::runtime_error("matio: cannot write the log to " + path);
}

// ---- the .mat from a raw file: matio's level-5 layout of Log::writeMat (uncompressed), written by hand so that
// the columns never need to be in memory whole ----

namespace {

constexpr std::uint32_t miINT8 = 1, miINT32 = 5, miUINT32 = 6, miDOUBLE = 9, miMATRIX = 14;
constexpr std::uint32_t mxSTRUCT_CLASS = 2, mxDOUBLE_CLASS = 6;

std::uint64_t pad8(std::uint64_t n) { return (n + 7) / 8 * 8; }

// matio's field-name width: the longest name + 1, grown until nfields × width is a multiple of 8.
std::uint64_t fieldNameWidth(const std::vector<std::string>& fields) {
  std::uint64_t width = 0;
  for (const auto& f : fields) width = std::max<std::uint64_t>(width, f.size());
  ++width;
  while ((fields.size() * width) % 8 != 0) ++width;
  return width;
}

// The array name element: small (4 bytes of data in the tag's word) up to 4 characters, as matio writes it.
std::uint64_t nameBytes(const std::string& name) { return name.size() <= 4 ? 8 : 8 + pad8(name.size()); }

std::uint64_t fieldBytes(std::uint64_t rows) { return 16 + 16 + 8 + 8 + 8 * rows; }  // flags, dims, "", data

struct Out {
  std::FILE* f;
  std::string path;
  void bytes(const void* p, std::size_t n) {
    if (n && std::fwrite(p, 1, n, f) != n) throw std::runtime_error("error while writing " + path + ": " + std::strerror(errno));
  }
  void u32(std::uint32_t x) { bytes(&x, 4); }
  void i32(std::int32_t x) { bytes(&x, 4); }
  void zeros(std::size_t n) {
    static const char z[8] = {};
    bytes(z, n);
  }
};

}  // namespace

std::uint64_t matVariableBytes(std::uint64_t rows, const std::vector<std::string>& columns, const std::string& variable) {
  const auto fields = io::matFieldNames(columns);
  return 16 + 16 + nameBytes(variable) + 8 + 8 + fields.size() * fieldNameWidth(fields) +
         fields.size() * (8 + fieldBytes(rows));
}

void checkMatSize(std::uint64_t rows, const std::vector<std::string>& columns, const std::string& mat_path,
                  const std::string& variable, const std::string& complete) {
  const std::uint64_t total = matVariableBytes(rows, columns, variable);
  if (total > kMatMaxVariableBytes || rows > 0x7FFFFFFFull) {
    char text[200];
    std::snprintf(text, sizeof text, "%.2f GiB", static_cast<double>(total) / (1024.0 * 1024.0 * 1024.0));
    throw MatTooLarge(mat_path + " not written: the log (" + std::to_string(rows) + " rows x " + std::to_string(columns.size()) +
                      " columns) would make a " + text +
                      " MATLAB variable, more than the 4 GiB a level-5 .mat variable can hold" +
                      (complete.empty() ? std::string() : "; the log is complete in " + complete));
  }
}

void writeMatFromRaw(const std::string& raw_path, const std::vector<std::string>& columns, std::uint64_t rows,
                     const std::string& mat_path, const std::string& variable, const std::string& complete) {
  checkMatSize(rows, columns, mat_path, variable, complete);
  const std::uint64_t total = matVariableBytes(rows, columns, variable);
  const std::vector<std::string> fields = io::matFieldNames(columns);
  const std::uint64_t nf = fields.size(), width = fieldNameWidth(fields);
  {  // matio writes the 128-byte header (its text, version and endianness)
    mat_t* mat = Mat_CreateVer(mat_path.c_str(), nullptr, MAT_FT_MAT5);
    if (!mat) throw std::runtime_error("cannot write " + mat_path);
    Mat_Close(mat);
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(mat_path.c_str(), "r+b"), &std::fclose);
  if (!file) throw std::runtime_error("cannot write " + mat_path);
  if (std::fseek(file.get(), 0, SEEK_END) != 0 || std::ftell(file.get()) != 128)
    throw std::runtime_error("matio wrote an unexpected header to " + mat_path);
  Out out{file.get(), mat_path};
  out.u32(miMATRIX);
  out.u32(static_cast<std::uint32_t>(total));
  out.u32(miUINT32), out.u32(8), out.u32(mxSTRUCT_CLASS), out.u32(0);
  out.u32(miINT32), out.u32(8), out.i32(1), out.i32(1);
  if (variable.size() <= 4) {
    out.u32(miINT8 | static_cast<std::uint32_t>(variable.size()) << 16);
    out.bytes(variable.data(), variable.size());
    out.zeros(4 - variable.size());
  } else {
    out.u32(miINT8), out.u32(static_cast<std::uint32_t>(variable.size()));
    out.bytes(variable.data(), variable.size());
    out.zeros(pad8(variable.size()) - variable.size());
  }
  out.u32(miINT32 | 4u << 16), out.u32(static_cast<std::uint32_t>(width));
  out.u32(miINT8), out.u32(static_cast<std::uint32_t>(nf * width));
  std::vector<char> name(width);
  for (const auto& f : fields) {
    std::fill(name.begin(), name.end(), 0);
    std::copy(f.begin(), f.end(), name.begin());
    out.bytes(name.data(), name.size());
  }
  const long first_field = std::ftell(file.get());
  // Each field's header, its data left to the pass below.
  for (std::uint64_t c = 0; c < nf; ++c) {
    if (std::fseek(file.get(), first_field + static_cast<long>(c * (8 + fieldBytes(rows))), SEEK_SET) != 0)
      throw std::runtime_error("cannot seek in " + mat_path);
    out.u32(miMATRIX), out.u32(static_cast<std::uint32_t>(fieldBytes(rows)));
    out.u32(miUINT32), out.u32(8), out.u32(mxDOUBLE_CLASS), out.u32(0);
    out.u32(miINT32), out.u32(8), out.i32(static_cast<std::int32_t>(rows)), out.i32(1);
    out.u32(miINT8), out.u32(0);
    out.u32(miDOUBLE), out.u32(static_cast<std::uint32_t>(8 * rows));
  }
  // The data: blocks of rows from the raw file, each column's part written at its place.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> raw(std::fopen(raw_path.c_str(), "rb"), &std::fclose);
  if (!raw) throw std::runtime_error("cannot read " + raw_path);
  const std::uint64_t block = std::max<std::uint64_t>(1, (8u << 20) / (8 * std::max<std::uint64_t>(1, nf)));
  std::vector<double> in(static_cast<std::size_t>(block * nf)), column(static_cast<std::size_t>(block));
  for (std::uint64_t r0 = 0; r0 < rows; r0 += block) {
    const std::uint64_t n = std::min(block, rows - r0);
    if (std::fread(in.data(), sizeof(double) * nf, n, raw.get()) != n)
      throw std::runtime_error(raw_path + " ends before its " + std::to_string(rows) + " rows");
    for (std::uint64_t c = 0; c < nf; ++c) {
      for (std::uint64_t r = 0; r < n; ++r) column[r] = in[r * nf + c];
      const std::uint64_t at = static_cast<std::uint64_t>(first_field) + c * (8 + fieldBytes(rows)) + 8 + 48 + 8 * r0;
      if (fseeko(file.get(), static_cast<off_t>(at), SEEK_SET) != 0) throw std::runtime_error("cannot seek in " + mat_path);
      out.bytes(column.data(), static_cast<std::size_t>(8 * n));
    }
  }
  if (std::fflush(file.get()) != 0 || std::ferror(file.get()))
    throw std::runtime_error("error while writing " + mat_path + ": " + std::strerror(errno));
}

// ---- CsvStream ----

CsvStream::CsvStream(const std::string& path, const std::vector<std::string>& columns, const std::string& raw_path)
    : path_(path), raw_path_(raw_path), cols_(static_cast<int>(columns.size())) {
  csv_ = std::fopen(path.c_str(), "w");
  if (!csv_) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  std::setvbuf(csv_, nullptr, _IONBF, 0);  // buffered here, in text_
  // A value takes at most 20 characters in %.12g ("-1.23456789012e-308"), plus its separator.
  row_max_ = static_cast<std::size_t>(cols_) * 24 + 2;
  text_.resize(std::max(kBufferBytes, 2 * row_max_));
  std::string header;
  for (int c = 0; c < cols_; ++c) header += (c ? "," : "") + csvField(columns[static_cast<std::size_t>(c)]);
  header += '\n';
  writeOut(csv_, header.data(), header.size());
  if (!raw_path.empty()) {
    raw_ = std::fopen(raw_path.c_str(), "wb");
    if (!raw_) {
      const std::string why = std::strerror(errno);
      release();
      throw std::runtime_error("cannot write " + raw_path + ": " + why);
    }
    std::setvbuf(raw_, nullptr, _IONBF, 0);
    raw_buffer_.resize(std::max<std::size_t>(kBufferBytes / sizeof(double), 2 * static_cast<std::size_t>(cols_)));
  }
  last_flush_ = std::chrono::steady_clock::now();
}

CsvStream::CsvStream(CsvStream&& o) noexcept { *this = std::move(o); }

CsvStream& CsvStream::operator=(CsvStream&& o) noexcept {
  if (this != &o) {
    if (csv_) {
      try {
        flush();
      } catch (...) {
      }
      release();
    }
    path_ = std::move(o.path_);
    raw_path_ = std::move(o.raw_path_);
    csv_ = std::exchange(o.csv_, nullptr);
    raw_ = std::exchange(o.raw_, nullptr);
    cols_ = o.cols_;
    text_ = std::move(o.text_);
    used_ = std::exchange(o.used_, 0);
    row_max_ = o.row_max_;
    raw_buffer_ = std::move(o.raw_buffer_);
    raw_used_ = std::exchange(o.raw_used_, 0);
    rows_ = o.rows_;
    failed_ = o.failed_;
    last_flush_ = o.last_flush_;
  }
  return *this;
}

CsvStream::~CsvStream() {
  if (!csv_) return;
  try {
    flush();
  } catch (...) {
  }
  release();
}

void CsvStream::release() noexcept {
  if (csv_) std::fclose(csv_);
  if (raw_) std::fclose(raw_);
  csv_ = raw_ = nullptr;
}

void CsvStream::writeOut(std::FILE* f, const char* data, std::size_t n) {
  if (n && std::fwrite(data, 1, n, f) != n) {
    failed_ = true;
    throw std::runtime_error("error while writing " + (f == csv_ ? path_ : raw_path_) + ": " + std::strerror(errno));
  }
}

void CsvStream::append(const Eigen::Ref<const Eigen::VectorXd>& row) {
  if (!csv_) throw std::logic_error("CsvStream::append: the stream is closed");
  if (row.size() != cols_)
    throw std::invalid_argument("CsvStream::append: a row of " + std::to_string(row.size()) + " values for " +
                                std::to_string(cols_) + " columns");
  if (used_ + row_max_ > text_.size()) flush();
  char* p = text_.data() + used_;
  char* const end = text_.data() + text_.size();
  for (int c = 0; c < cols_; ++c) p += std::snprintf(p, static_cast<std::size_t>(end - p), c ? ",%.12g" : "%.12g", row[c]);
  *p++ = '\n';
  used_ = static_cast<std::size_t>(p - text_.data());
  if (raw_) {
    if (raw_used_ + static_cast<std::size_t>(cols_) > raw_buffer_.size()) flush();
    for (int c = 0; c < cols_; ++c) raw_buffer_[raw_used_++] = row[c];
  }
  // At least once a second on disk (a run followed with tail -f; a killed one loses at most that).
  if (++rows_ % 64 == 0 && std::chrono::steady_clock::now() - last_flush_ > std::chrono::seconds(1)) flush();
}

void CsvStream::flush() {
  if (!csv_) return;
  writeOut(csv_, text_.data(), used_);
  used_ = 0;
  if (raw_) {
    writeOut(raw_, reinterpret_cast<const char*>(raw_buffer_.data()), raw_used_ * sizeof(double));
    raw_used_ = 0;
  }
  last_flush_ = std::chrono::steady_clock::now();
}

void CsvStream::close() {
  if (!csv_) return;
  try {
    flush();
  } catch (...) {
    release();
    throw;
  }
  const bool bad = failed_ || std::ferror(csv_) || (raw_ && std::ferror(raw_));
  const int rc = std::fclose(csv_) | (raw_ ? std::fclose(raw_) : 0);
  csv_ = raw_ = nullptr;
  if (bad || rc != 0) throw std::runtime_error("error while writing " + path_);
}

// ---- DecimatedLog ----

DecimatedLog::DecimatedLog(std::vector<std::string> columns, int capacity, std::int64_t stride)
    : log_(std::move(columns)), capacity_(std::max(2, capacity)), stride_(std::max<std::int64_t>(1, stride)) {
  log_.reserve(capacity_ + 1);
  last_.setZero(log_.cols());
}

void DecimatedLog::add(std::int64_t k, const Eigen::Ref<const Eigen::VectorXd>& row) {
  last_k_ = k;
  if (k % stride_ != 0) {
    last_ = row;
    return;
  }
  if (log_.rows() == capacity_) {  // full: keep cycles 0, 2s, 4s, …
    log_.dropOddRows();
    stride_ *= 2;
    if (k % stride_ != 0) {
      last_ = row;
      return;
    }
  }
  log_.append(row);
  last_kept_ = k;
}

void DecimatedLog::finish() {
  if (last_k_ >= 0 && last_kept_ != last_k_) {
    log_.append(last_);
    last_kept_ = last_k_;
  }
}

}  // namespace mot::io
