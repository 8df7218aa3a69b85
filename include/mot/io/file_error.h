#pragma once
// FileError: what every mot::io loader throws for a bad problem file. It is a std::invalid_argument (MoT's one
// error policy for bad configuration) whose message reads
//
//     squat.yaml:12:9: tasks.LFoot.link: unknown link 'l_sol'; did you mean 'l_sole', 'r_sole', 'l_ankle'?
//
// i.e. FILE:LINE:COLUMN (1-based, from the YAML node that holds the culprit), the KEY path inside the file
// (dot-separated, sequence entries as [i]), then the reason. The parts are also available separately, so a
// caller (an editor plugin, a test) does not have to parse the message.
#include <stdexcept>
#include <string>

namespace mot::io {

class FileError : public std::invalid_argument {
 public:
  /// line, column: 1-based; 0 when unknown (e.g. the file cannot be read at all).
  FileError(std::string file, int line, int column, std::string key, const std::string& reason);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_ = 0, column_ = 0;
  std::string key_, reason_;
};

}  // namespace mot::io
