#include "mot/common/warnings.h"

#include <iostream>
#include <mutex>
#include <set>
#include <string>

namespace mot {

namespace {
std::mutex g_mutex;
std::set<std::string> g_seen;
std::size_t g_count = 0;
std::function<void(const std::string&)> g_sink;
}  // namespace

void warn(const std::string& text) {
  std::function<void(const std::string&)> sink;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    ++g_count;
    if (!g_seen.insert(text).second) return;
    sink = g_sink;
  }
  if (sink)
    sink(text);
  else
    std::cerr << "MoT warning: " << text << "\n";
}

std::size_t warningCount() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_count;
}

std::function<void(const std::string&)> setWarningSink(std::function<void(const std::string&)> sink) {
  std::lock_guard<std::mutex> lock(g_mutex);
  auto previous = std::move(g_sink);
  g_sink = std::move(sink);
  return previous;
}

}  // namespace mot
