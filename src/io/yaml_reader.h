#pragma once
// Reader: a yaml-cpp node together with where it came from (file, key path, line), so that every typed read
// either succeeds or throws a FileError naming FILE:LINE:COLUMN and the KEY. Private to src/io (yaml-cpp is a
// private dependency of libmot: no public header includes it).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "mot/io/file_error.h"

namespace mot::model {
class ModelInterface;
}

namespace mot::io::detail {

/// The largest size of a number in a problem file: beyond it, squares (costs, norms) overflow.
inline constexpr double kLargestNumber = 1e150;

/// Throws a FileError at the second of two equal keys in any map of the document.
void refuseDuplicateKeys(const std::string& file, const YAML::Node& document);

class Reader {
 public:
  /// The document root of `file`.
  Reader(std::shared_ptr<const std::string> file, YAML::Node node);

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return *file_; }
  const std::string& key() const { return key_; }
  /// 1-based line and column of the node (of the nearest parent that exists, for a missing key).
  int line() const { return mark_.line + 1; }
  int column() const { return mark_.column + 1; }
  const YAML::Mark& mark() const { return mark_; }

  bool defined() const { return node_.IsDefined() && !node_.IsNull(); }
  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  bool has(const std::string& k) const;

  /// node[k] (possibly missing: then its mark is this node's).
  Reader operator[](const std::string& k) const;
  /// A required key: throws "missing required key" when absent.
  Reader required(const std::string& k) const;
  /// Entry i of a sequence.
  Reader operator[](std::size_t i) const;
  std::size_t size() const { return node_.size(); }
  /// The entries of a map, in file order: (key text, value reader; its mark is the key's when the value is null).
  std::vector<std::pair<std::string, Reader>> entries() const;

  [[noreturn]] void fail(const std::string& reason) const;
  /// Throws unless every key of this map is one of `allowed` (suggesting the closest); also requires a map.
  void checkKeys(const std::vector<std::string>& allowed, const std::string& what) const;
  void requireMap(const std::string& what) const;

  /// A finite number of size at most kLargestNumber (NaN, ±∞ and ±1e308 refused with this key's line).
  double number() const;
  /// The same, ±∞ allowed (a key where infinity means "no limit").
  double numberOrInfinity() const;
  double number(const std::string& k, double fallback) const;
  /// A whole number in [lo, hi] (2.5, 1e20 and −5 for a count refused with this key's line and the range).
  int integer(int lo, int hi) const;
  int integer(const std::string& k, int fallback, int lo, int hi) const;
  bool boolean() const;
  bool boolean(const std::string& k, bool fallback) const;
  std::string string() const;
  std::string string(const std::string& k, const std::string& fallback) const;
  /// A sequence of numbers; `size` ≥ 0 checks the length.
  Eigen::VectorXd vector(int size = -1) const;
  /// A sequence of `rows` sequences of `cols` numbers (−1: any, but rectangular).
  Eigen::MatrixXd matrix(int rows = -1, int cols = -1) const;
  std::vector<std::string> strings() const;
  std::vector<int> integers() const;
  /// A link name of the model, checked here (so the error points at this key).
  std::string link(const model::ModelInterface& model) const;

 private:
  Reader(std::shared_ptr<const std::string> file, YAML::Node node, std::string key, YAML::Mark mark);

  std::shared_ptr<const std::string> file_;
  YAML::Node node_;
  std::string key_;
  YAML::Mark mark_;
};

/// Runs f(); a std::invalid_argument from the library (not already a FileError) is rethrown at `at`.
template <class F>
auto attempt(const Reader& at, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const FileError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    at.fail(e.what());
  }
}

}  // namespace mot::io::detail
