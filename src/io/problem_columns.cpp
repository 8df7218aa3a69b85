#include "problem_columns.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/gaze.h"
#include "mot/tasks/velocity/postural.h"

namespace mot::io::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

double margin(const constraints::Constraint& c, const Eigen::VectorXd& x) {
  double m = kInf;
  if (c.hasBounds())
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      if (std::isfinite(c.upperBound()[i])) m = std::min(m, c.upperBound()[i] - x[i]);
      if (std::isfinite(c.lowerBound()[i])) m = std::min(m, x[i] - c.lowerBound()[i]);
    }
  if (c.rows() > 0) {
    const Eigen::VectorXd y = c.A() * x;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      if (std::isfinite(c.upperA()[i])) m = std::min(m, c.upperA()[i] - y[i]);
      if (std::isfinite(c.lowerA()[i])) m = std::min(m, y[i] - c.lowerA()[i]);
    }
  }
  return m;
}

ProblemColumns::ProblemColumns(LoadedProblem& p, std::vector<std::string>& columns) : p_(p) {
  for (const std::string& name : p.taskNames()) {
    TaskColumns tc;
    tc.task = p.task(name).get();
    tc.cost = static_cast<int>(columns.size());
    columns.push_back(name + "_cost");
    const bool has_error = dynamic_cast<tasks::velocity::Com*>(tc.task) ||
                           dynamic_cast<tasks::velocity::Cartesian*>(tc.task) ||
                           dynamic_cast<tasks::velocity::Postural*>(tc.task) ||
                           dynamic_cast<tasks::velocity::Gaze*>(tc.task);
    if (has_error) {
      tc.error = static_cast<int>(columns.size());
      columns.push_back(name + "_error");
    }
    if (dynamic_cast<tasks::velocity::Com*>(tc.task) || dynamic_cast<tasks::velocity::Cartesian*>(tc.task)) {
      tc.position = static_cast<int>(columns.size());
      for (const char* axis : {"_x", "_y", "_z"}) columns.push_back(name + axis);
      for (const char* axis : {"_ref_x", "_ref_y", "_ref_z"}) columns.push_back(name + axis);
    }
    tasks_.push_back(tc);
  }
  margins_ = static_cast<int>(columns.size());
  for (const auto& name : p.constraintNames()) columns.push_back(name + "_margin");
  q_margin_ = static_cast<int>(columns.size());
  columns.push_back("q_limit_margin");
  columns.push_back("violation");
}

void ProblemColumns::fill(Eigen::VectorXd& row, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  for (const auto& tc : tasks_) {
    row[tc.cost] = tc.task->computeCost(v);
    if (auto* com = dynamic_cast<tasks::velocity::Com*>(tc.task)) {
      row[tc.error] = com->error().norm();
      row.segment<3>(tc.position) = com->actualPosition();
      row.segment<3>(tc.position + 3) = com->reference();
    } else if (auto* cart = dynamic_cast<tasks::velocity::Cartesian*>(tc.task)) {
      row[tc.error] = cart->error().norm();
      row.segment<3>(tc.position) = cart->actualPose().translation();
      row.segment<3>(tc.position + 3) = cart->reference().translation();
    } else if (auto* post = dynamic_cast<tasks::velocity::Postural*>(tc.task)) {
      row[tc.error] = post->error().norm();
    } else if (auto* gaze = dynamic_cast<tasks::velocity::Gaze*>(tc.task)) {
      row[tc.error] = gaze->error().norm();
    }
  }
  for (std::size_t i = 0; i < p_.constraintNames().size(); ++i)
    row[margins_ + static_cast<int>(i)] = margin(*p_.constraint(p_.constraintNames()[i]), v);
  const auto& model = p_.model();
  double q_margin = kInf;
  for (int i = model.isFloatingBase() ? 7 : 0; i < model.nq(); ++i) {
    if (std::isfinite(model.qMax()[i])) q_margin = std::min(q_margin, model.qMax()[i] - q[i]);
    if (std::isfinite(model.qMin()[i])) q_margin = std::min(q_margin, q[i] - model.qMin()[i]);
  }
  row[q_margin_] = q_margin;
  row[q_margin_ + 1] = p_.autoStack().constraintViolation(v);
}

}  // namespace mot::io::detail
