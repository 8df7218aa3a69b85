// The founding paper's contact force optimisation: COMAN standing on two rocks (ankle rolls ±45°).
// The contact wrenches must compensate gravity with zero angular-momentum rate. With friction cones
// (μ = 0.5, per-axis pyramid) and wrench limits (±300), iHQP tilts the forces into the cones; without
// cones, eHQP returns vertical forces that would slip.
//
//     two_rocks [MODELS_DIR]
#include <cstdio>
#include <memory>
#include <string>

#include "mot/constraints/aggregated.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"
#include "mot/solvers/ehqp.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/force/com.h"

namespace {

void print(const char* title, const mot::force::Contacts& contacts, const Eigen::VectorXd& x) {
  std::printf("%s\n  %-8s %-48s %s\n", title, "contact", "world wrench [fx fy fz tx ty tz] (N, N m)",
              "force in the sole frame (N)");
  for (int i = 0; i < contacts.size(); ++i) {
    const Eigen::VectorXd w = x.segment<6>(contacts.offset(i));
    const Eigen::VectorXd local = contacts.localWrench(x, i);
    std::printf("  %-8s [%6.1f %6.1f %6.1f %5.2f %5.2f %5.2f]   [%6.1f %6.1f %6.1f]\n", contacts.linkName(i).c_str(),
                w[0], w[1], w[2], w[3], w[4], w[5], local[0], local[1], local[2]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string models = argc > 1 ? argv[1] : MOT_MODELS_DIR;
  auto model = mot::model::loadModel(models + "/coman/coman_floating_base.urdf");
  Eigen::VectorXd q(model->nq());
  model->neutral(q);
  q[model->jointIndexQ("LAnkLat")] = M_PI / 4;
  q[model->jointIndexQ("RAnkLat")] = -M_PI / 4;
  model->setJointPosition(q);
  model->update();

  using namespace mot::constraints::force;
  // Shared: the force tasks and constraints keep it (and the model) alive.
  auto contacts = std::make_shared<mot::force::Contacts>(model, std::vector<std::string>{"l_sole", "r_sole"});
  auto com = std::make_shared<mot::tasks::force::CoM>(contacts);  // m(c̈ − g) = Σf, k̇ = 0
  auto cones = std::make_shared<FrictionCones>(contacts, 0.5, ConeLinearization::PerAxis);
  auto limits = std::make_shared<WrenchLimits>(contacts, 300.0);

  mot::stack::AutoStack with_cones(com << (cones + limits));
  with_cones.update();
  mot::solvers::IhqpOptions options;
  options.regularization = 1e-12;  // forces are ~100 N: keep the ½λ‖x‖² tie-breaker's bias below 1e-6 N
  mot::solvers::Ihqp ihqp(with_cones.problem(), options);
  Eigen::VectorXd x;
  const auto status = ihqp.solve(with_cones.problem(), x);
  print(("iHQP, (CoM) << (FrictionCones + WrenchLimits): " + std::string(mot::solvers::toString(status))).c_str(),
        *contacts, x);

  mot::stack::AutoStack without_cones{mot::stack::Stack(com)};
  without_cones.update();
  mot::solvers::Ehqp ehqp(without_cones.problem());
  const auto status_e = ehqp.solve(without_cones.problem(), x);
  print(("eHQP, (CoM) without cones: " + std::string(mot::solvers::toString(status_e))).c_str(), *contacts, x);
  std::printf("  sum of normal forces %.3f N = m g = %.3f N\n", x[2] + x[8], model->getMass() * 9.81);
  return status == mot::solvers::Status::Optimal && status_e == mot::solvers::Status::Optimal ? 0 : 1;
}
