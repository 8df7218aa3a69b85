#include "mot/stack/stack.h"

#include <algorithm>
#include <stdexcept>

namespace mot::stack {
namespace {
void addUnique(std::vector<constraints::Constraint::Ptr>& list, const constraints::Constraint::Ptr& c) {
  if (!c) throw std::invalid_argument("stack: null constraint");
  if (std::find(list.begin(), list.end(), c) == list.end()) list.push_back(c);
}
}  // namespace

Level& Level::add(const constraints::Constraint::Ptr& constraint) {
  addUnique(constraints, constraint);
  return *this;
}

Stack::Stack(const tasks::Task::Ptr& task) { addLevel(Level{task, {}}); }

Stack::Stack(Level level) { addLevel(std::move(level)); }

Stack& Stack::addLevel(Level level) {
  if (!level.task) throw std::invalid_argument("stack: null task");
  levels_.push_back(std::move(level));
  return *this;
}

Stack& Stack::append(const Stack& other) {
  for (const Level& l : other.levels_) levels_.push_back(l);
  for (const auto& c : other.global_) addGlobal(c);
  return *this;
}

Stack& Stack::addGlobal(const constraints::Constraint::Ptr& constraint) {
  addUnique(global_, constraint);
  return *this;
}

}  // namespace mot::stack
