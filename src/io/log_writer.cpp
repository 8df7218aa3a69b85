#include "mot/io/log_writer.h"

#include <algorithm>

#include <matio.h>

#include <cctype>
#include <cstdio>
#include <memory>
#include <set>
#include <stdexcept>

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

void Log::writeCsv(const std::string& path) const {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error("cannot write " + path);
  for (int c = 0; c < cols(); ++c) std::fprintf(f.get(), "%s%s", c ? "," : "", columns_[static_cast<std::size_t>(c)].c_str());
  std::fputc('\n', f.get());
  for (int r = 0; r < rows(); ++r) {
    for (int c = 0; c < cols(); ++c) std::fprintf(f.get(), c ? ",%.12g" : "%.12g", at(r, c));
    std::fputc('\n', f.get());
  }
  if (std::ferror(f.get())) throw std::runtime_error("error while writing " + path);
}

std::vector<std::string> Log::matFieldNames() const {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (const auto& name : columns_) {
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

}  // namespace mot::io
