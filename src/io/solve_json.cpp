#include "mot/io/solve_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "mot/dynamics/inverse_dynamics.h"

namespace mot::io {
namespace {

using Json = nlohmann::ordered_json;

// JSON numbers: non-finite values are not JSON, so null.
Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json levels(const SolveReport& r) {
  Json out = Json::array();
  for (std::size_t i = 0; i < r.levels.size(); ++i) {
    Json level{{"level", i},
               {"tasks", r.levels[i].label},
               {"rows", r.levels[i].rows},
               {"cost", number(r.levels[i].cost)},
               {"residual", number(r.levels[i].residual)}};
    if (i < r.diagnosis.size()) {  // what blocks the level, by name
      const auto& d = r.diagnosis[i];
      level["status"] = d.solved ? "Optimal" : (d.status == solvers::Status::Optimal ? "not solved" : solvers::toString(d.status));
      level["attained"] = d.attained;
      level["active"] = Json::array();
      for (const auto& row : d.active)
        level["active"].push_back({{"row", row.name}, {"multiplier", number(row.multiplier)}, {"equality", row.equality}});
      level["conflict"] = d.conflict;
    }
    out.push_back(level);
  }
  return out;
}

// Per contact, its wrench in x (null without a solution: a failed first solve).
Json wrenches(const LoadedProblem& p, const Eigen::VectorXd& x) {
  const auto& contacts = *p.contacts();
  const bool have_x = x.size() == p.layout().n();
  Json out = Json::object();
  for (int i = 0; i < contacts.size(); ++i) {
    Json w = nullptr;
    if (have_x) {
      w = Json::array();
      const int offset = p.layout().offset(wrenchBlock(contacts.linkName(i)));
      for (int k = 0; k < contacts.wrenchSize(); ++k) w.push_back(number(x[offset + k]));
    }
    out[contacts.linkName(i)] = w;
  }
  return out;
}

// The actuated joints' torques of an inverse-dynamics solution (mot/dynamics/inverse_dynamics.h), by joint.
Json torques(const LoadedProblem& p, const Eigen::VectorXd& x) {
  if (x.size() != p.layout().n()) return nullptr;
  dynamics::InverseDynamics id(p.modelPtr(), p.contacts());
  const int nv = p.model().nv();
  id.compute(x.head(nv), x.tail(x.size() - nv));
  Json out = Json::object();
  const int first = nv - static_cast<int>(id.torques().size());
  for (int i = first; i < nv; ++i) out[p.model().jointNameOfV(i)] = number(id.torques()[i - first]);
  return out;
}

}  // namespace

std::string solveReportJson(const LoadedProblem& p, const SolveReport& r) {
  Json o;
  o["file"] = p.path();
  o["model"] = p.model().name();
  o["problem"] = p.isForceProblem() ? "force" : p.variablesName();
  o["solver"] = p.solverName();
  o["stack"] = p.stackExpression();
  o["status"] = solvers::toString(r.status);
  o["n"] = r.x.size();
  o["solve_time_us"] = std::round(r.solve_us * 10.0) / 10.0;
  o["solution"] = Json::array();
  for (Eigen::Index i = 0; i < r.x.size(); ++i) o["solution"].push_back(number(r.x[i]));
  o["levels"] = levels(r);
  o["constraint_violation"] = number(r.violation);
  // SelfCollision's pairs left out at the start (closer than d_s), never silently.
  o["dropped_collision_pairs"] = Json::array();
  for (const auto& d : droppedCollisionPairs(p))
    o["dropped_collision_pairs"].push_back({{"constraint", d.constraint}, {"links", d.links}, {"distance", number(d.distance)}});
  if (p.contacts()) o["wrenches"] = wrenches(p, r.x);
  if (p.isInverseDynamics()) o["torques"] = torques(p, r.x);
  return o.dump(2);
}

}  // namespace mot::io
