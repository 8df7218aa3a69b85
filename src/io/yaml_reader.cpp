#include "yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "mot/common/names.h"
#include "mot/model/model_interface.h"

namespace mot::io {

FileError::FileError(std::string file, int line, int column, std::string key, const std::string& reason)
    : std::invalid_argument(file + (line > 0 ? ":" + std::to_string(line) + ":" + std::to_string(column) : "") + ": " +
                            (key.empty() ? "" : key + ": ") + reason),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      reason_(reason) {}

}  // namespace mot::io

namespace mot::io::detail {

namespace {
std::string join(const std::string& parent, const std::string& k) { return parent.empty() ? k : parent + "." + k; }
}  // namespace

void refuseDuplicateKeys(const std::string& file, const YAML::Node& document) {
  // yaml-cpp keeps both entries of a repeated key and node[key] reads the first: refused here, everywhere in
  // the document. An explicit stack: a deeply nested file must not overflow the call stack.
  std::vector<std::pair<YAML::Node, std::string>> todo{{document, ""}};
  std::map<std::string, YAML::Mark> seen;
  while (!todo.empty()) {
    const auto [node, path] = todo.back();
    todo.pop_back();
    if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) todo.emplace_back(node[i], path + "[" + std::to_string(i) + "]");
    } else if (node.IsMap()) {
      seen.clear();
      for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
        if (it->first.IsScalar()) {
          if (const auto [at, fresh] = seen.emplace(k, it->first.Mark()); !fresh)
            throw FileError(file, it->first.Mark().line + 1, it->first.Mark().column + 1, join(path, k),
                            "the key '" + k + "' appears twice in this map (first at line " +
                                std::to_string(at->second.line + 1) + "): one of them would be ignored");
        }
        todo.emplace_back(it->second, join(path, k));
      }
    }
  }
}

Reader::Reader(std::shared_ptr<const std::string> file, YAML::Node node)
    : Reader(std::move(file), node, "", node.Mark()) {}

Reader::Reader(std::shared_ptr<const std::string> file, YAML::Node node, std::string key, YAML::Mark mark)
    // A missing key gives yaml-cpp's "zombie" node, on which most queries throw: keep a valid undefined node
    // instead (constructed, not assigned: Node::operator= writes through to the referenced node).
    : file_(std::move(file)),
      node_(node.IsDefined() ? node : YAML::Node(YAML::NodeType::Undefined)),
      key_(std::move(key)),
      mark_(mark) {
  if (node_.IsDefined() && !node_.Mark().is_null()) mark_ = node_.Mark();
  if (mark_.is_null()) mark_ = YAML::Mark();
}

bool Reader::has(const std::string& k) const {
  if (!node_.IsMap()) return false;
  const YAML::Node& self = node_;  // const operator[]: never inserts a key
  return self[k].IsDefined();
}

Reader Reader::operator[](const std::string& k) const {
  if (!node_.IsMap()) return Reader(file_, YAML::Node(YAML::NodeType::Undefined), join(key_, k), mark_);
  const YAML::Node& self = node_;
  return Reader(file_, self[k], join(key_, k), mark_);
}

Reader Reader::required(const std::string& k) const {
  Reader r = (*this)[k];
  if (!r.node_.IsDefined()) {
    Reader at = *this;
    at.fail("missing required key '" + k + "'");
  }
  return r;
}

Reader Reader::operator[](std::size_t i) const {
  const YAML::Node& self = node_;
  return Reader(file_, self[i], key_ + "[" + std::to_string(i) + "]", mark_);
}

std::vector<std::pair<std::string, Reader>> Reader::entries() const {
  std::vector<std::pair<std::string, Reader>> out;
  if (!node_.IsMap()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    // A null value (`key:` alone) has no useful mark of its own: point at the key.
    YAML::Mark m = it->first.Mark();
    out.emplace_back(k, Reader(file_, it->second, join(key_, k), m));
  }
  return out;
}

void Reader::fail(const std::string& reason) const { throw FileError(*file_, line(), column(), key_, reason); }

void Reader::requireMap(const std::string& what) const {
  if (!node_.IsMap()) fail("expected a map (key: value) for " + what);
}

void Reader::checkKeys(const std::vector<std::string>& allowed, const std::string& what) const {
  requireMap(what);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    Reader at(file_, it->first, join(key_, k), it->first.Mark());
    std::string msg = "unknown key '" + k + "' for " + what;
    const auto close = closestNames(k, allowed);
    if (!close.empty()) {
      msg += "; did you mean ";
      for (std::size_t i = 0; i < close.size(); ++i) msg += (i ? ", '" : "'") + close[i] + "'";
      msg += "?";
    }
    at.fail(msg);
  }
}

double Reader::numberOrInfinity() const {
  if (!node_.IsDefined() || !node_.IsScalar()) fail("expected a number");
  double value = 0;
  if (!YAML::convert<double>::decode(node_, value)) fail("expected a number, found '" + node_.Scalar() + "'");
  if (std::isnan(value)) fail("NaN is not allowed");
  if (std::isfinite(value) && std::abs(value) > kLargestNumber)
    fail("'" + node_.Scalar() + "' is too large (beyond ±1e150 its square overflows)");
  return value;
}

double Reader::number() const {
  const double value = numberOrInfinity();
  if (!std::isfinite(value)) fail("'" + node_.Scalar() + "' is not finite: a finite number is needed here");
  return value;
}

double Reader::number(const std::string& k, double fallback) const {
  const Reader r = (*this)[k];
  return r.node_.IsDefined() ? r.number() : fallback;
}

int Reader::integer(int lo, int hi) const {
  const double value = number();
  if (!(value >= lo && value <= hi && value == std::floor(value)))
    fail("expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not " + string());
  return static_cast<int>(value);
}

int Reader::integer(const std::string& k, int fallback, int lo, int hi) const {
  const Reader r = (*this)[k];
  return r.node_.IsDefined() ? r.integer(lo, hi) : fallback;
}

bool Reader::boolean() const {
  bool value = false;
  if (!node_.IsDefined() || !node_.IsScalar() || !YAML::convert<bool>::decode(node_, value))
    fail("expected true or false");
  return value;
}

bool Reader::boolean(const std::string& k, bool fallback) const {
  const Reader r = (*this)[k];
  return r.node_.IsDefined() ? r.boolean() : fallback;
}

std::string Reader::string() const {
  if (!node_.IsDefined() || !node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::string Reader::string(const std::string& k, const std::string& fallback) const {
  const Reader r = (*this)[k];
  return r.node_.IsDefined() ? r.string() : fallback;
}

Eigen::VectorXd Reader::vector(int size) const {
  if (!node_.IsSequence())
    fail(size >= 0 ? "expected a list of " + std::to_string(size) + " numbers" : "expected a list of numbers");
  if (size >= 0 && static_cast<int>(node_.size()) != size)
    fail("expected " + std::to_string(size) + " numbers, got " + std::to_string(node_.size()));
  Eigen::VectorXd v(static_cast<Eigen::Index>(node_.size()));
  for (std::size_t i = 0; i < node_.size(); ++i) v[static_cast<Eigen::Index>(i)] = (*this)[i].number();
  return v;
}

Eigen::MatrixXd Reader::matrix(int rows, int cols) const {
  if (!node_.IsSequence()) fail("expected a list of rows (lists of numbers)");
  if (rows >= 0 && static_cast<int>(node_.size()) != rows)
    fail("expected " + std::to_string(rows) + " rows, got " + std::to_string(node_.size()));
  if (node_.size() == 0) fail("expected at least one row");
  const Reader first = (*this)[std::size_t{0}];
  const int c = cols >= 0 ? cols : (first.isSequence() ? static_cast<int>(first.size()) : 0);
  Eigen::MatrixXd M(static_cast<Eigen::Index>(node_.size()), c);
  for (std::size_t i = 0; i < node_.size(); ++i) M.row(static_cast<Eigen::Index>(i)) = (*this)[i].vector(c).transpose();
  return M;
}

std::vector<std::string> Reader::strings() const {
  if (!node_.IsSequence()) fail("expected a list of names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back((*this)[i].string());
  return out;
}

std::vector<int> Reader::integers() const {
  if (!node_.IsSequence()) fail("expected a list of integers");
  std::vector<int> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const Reader r = (*this)[i];
    int value = 0;
    if (!r.node_.IsScalar() || !YAML::convert<int>::decode(r.node_, value)) r.fail("expected an integer");
    out.push_back(value);
  }
  return out;
}

std::string Reader::link(const model::ModelInterface& model) const {
  const std::string name = string();
  if (name == "world") return name;
  attempt(*this, [&] { return model.linkId(name); });
  return name;
}

}  // namespace mot::io::detail
