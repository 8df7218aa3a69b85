#include "mot/constraints/aggregated.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "mot/common/math.h"

namespace mot::constraints {
namespace {
const std::vector<Constraint::Ptr>& checked(const std::vector<Constraint::Ptr>& cs) {
  if (cs.empty()) throw std::invalid_argument("Aggregated constraint: needs at least one constraint");
  for (const auto& c : cs) {
    if (!c) throw std::invalid_argument("Aggregated constraint: null constraint");
    if (c->n() != cs.front()->n())
      throw std::invalid_argument("Aggregated constraint: '" + c->name() + "' has " + std::to_string(c->n()) +
                                  " variables, '" + cs.front()->name() + "' has " + std::to_string(cs.front()->n()));
    if (!sameBlocks(c->blocks(), cs.front()->blocks()))
      throw std::invalid_argument("Aggregated constraint: '" + c->name() + "' acts on " + describeBlocks(c->blocks()) +
                                  ", '" + cs.front()->name() + "' on " + describeBlocks(cs.front()->blocks()) +
                                  " (place both in one layout first: mot/stack/layout.h)");
  }
  return cs;
}

int totalRows(const std::vector<Constraint::Ptr>& cs) {
  int rows = 0;
  for (const auto& c : checked(cs)) rows += c->rows();
  return rows;
}

bool anyBounds(const std::vector<Constraint::Ptr>& cs) {
  return std::any_of(cs.begin(), cs.end(), [](const Constraint::Ptr& c) { return c->hasBounds(); });
}

std::string joinNames(const std::vector<Constraint::Ptr>& cs) {
  std::string name;
  for (const auto& c : checked(cs)) name += (name.empty() ? "" : "+") + c->name();
  return name;
}

}  // namespace

Aggregated::Aggregated(std::vector<Constraint::Ptr> constraints, std::string name)
    : Constraint(name.empty() ? joinNames(constraints) : name, checked(constraints).front()->n(),
                 totalRows(constraints), anyBounds(constraints)),
      constraints_(std::move(constraints)) {
  if (!constraints_.front()->blocks().empty()) setBlocks(constraints_.front()->blocks());
}

void Aggregated::computeConstraint() {
  if (hasBounds()) {
    lower_.setConstant(-kInf);
    upper_.setConstant(kInf);
  }
  int row = 0;
  for (const auto& c : constraints_) {
    if (c->hasBounds()) {
      lower_ = lower_.cwiseMax(c->lowerBound());
      upper_ = upper_.cwiseMin(c->upperBound());
    }
    const int r = c->rows();
    A_.middleRows(row, r) = c->A();
    lA_.segment(row, r) = c->lowerA();
    uA_.segment(row, r) = c->upperA();
    row += r;
  }
}

Aggregated::Ptr aggregate(Constraint::Ptr a, Constraint::Ptr b) {
  std::vector<Constraint::Ptr> cs;
  auto add = [&cs](const Constraint::Ptr& c) {
    if (std::find(cs.begin(), cs.end(), c) == cs.end()) cs.push_back(c);
  };
  for (const Constraint::Ptr* p : {&a, &b}) {
    auto* agg = dynamic_cast<Aggregated*>(p->get());
    if (agg && p->use_count() == 1 && agg->isActive()) {
      for (const auto& c : agg->childConstraints()) add(c);
    } else {
      add(*p);
    }
  }
  return std::make_shared<Aggregated>(std::move(cs));
}

int Aggregated::rowSubject(int row) const {
  int first = 0;
  for (const auto& c : constraints_) {
    if (row < c->rows()) {
      const int s = c->rowSubject(row);
      return s < 0 ? -1 : first + s;
    }
    row -= c->rows();
    first += c->rowSubjects();
  }
  return -1;
}

int Aggregated::rowSubjects() const {
  int subjects = 0;
  for (const auto& c : constraints_) subjects += c->rowSubjects();
  return subjects;
}

std::string Aggregated::subjectName(int subject) const {
  for (const auto& c : constraints_) {
    if (subject < c->rowSubjects()) return c->subjectName(subject);
    subject -= c->rowSubjects();
  }
  return Constraint::rowName(subject);
}

std::string Aggregated::rowName(int row) const {
  for (const auto& c : constraints_) {
    if (row < c->rows()) return c->rowName(row);
    row -= c->rows();
  }
  return Constraint::rowName(row);
}

}  // namespace mot::constraints
