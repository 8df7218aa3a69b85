#include "mot/common/warnings.h"

#include <iostream>
#include <mutex>
#include <set>
#include <string>

namespace mot {

void warn(const std::string& text) {
  static std::mutex mutex;
  static std::set<std::string> seen;
  std::lock_guard<std::mutex> lock(mutex);
  if (seen.insert(text).second) std::cerr << "MoT warning: " << text << "\n";
}

}  // namespace mot
