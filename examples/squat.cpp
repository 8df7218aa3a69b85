// The founding paper's whole-body velocity IK: COMAN (floating base) squats 0.2 m.
//
//     ((LFoot + RFoot) / CoM / (LWrist + RWrist) / Posture) << JointLimits << VelocityLimits
//
// feet fixed in the world, CoM lowered 0.2 m over 4 s (then held 1 s), wrists kept w.r.t. the Waist, posture
// last; 1 kHz. eHQP ignores the limits: it tracks the CoM and drives the knees past their upper limit.
// iHQP keeps every joint inside its limits and pays in CoM tracking. Writes OUT/{ehqp,ihqp}/squat.csv and
// squat_joints.csv in the layout of `mot run` logs, so that examples/plot_squat.py plots either.
//
//     squat [OUT_DIR] [MODELS_DIR] && /usr/bin/python3 examples/plot_squat.py OUT_DIR
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/model/model_interface.h"
#include "mot/solvers/ehqp.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/aggregated.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/postural.h"

namespace {

constexpr double kDt = 0.001, kDuration = 5.0, kRampTime = 4.0, kDepth = 0.2;

// Minimum-jerk ramp 0 → 1 over [0, T], and its time derivative.
double ramp(double t, double& rate) {
  const double s = std::min(std::max(t / kRampTime, 0.0), 1.0);
  rate = t < kRampTime ? (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / kRampTime : 0.0;
  return 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
}

template <class Solver>
int run(const std::string& models, const std::string& csv_path, const char* label) {
  auto model = mot::model::loadModel(models + "/coman/coman_floating_base.urdf");
  Eigen::VectorXd q(model->nq()), v = Eigen::VectorXd::Zero(model->nv());
  model->neutral(q);
  // a crouched posture to start from (knees bent 1 rad): the squat then pushes the knees into their limit
  for (const char* knee : {"LKneeSag", "RKneeSag"}) q[model->jointIndexQ(knee)] = 1.0;
  for (const char* hip : {"LHipSag", "RHipSag"}) q[model->jointIndexQ(hip)] = -0.5;
  for (const char* ankle : {"LAnkSag", "RAnkSag"}) q[model->jointIndexQ(ankle)] = -0.5;
  model->setJointPosition(q);
  model->update();

  using namespace mot::tasks::velocity;
  auto lfoot = std::make_shared<Cartesian>(model, "l_sole", "world", "LFoot");
  auto rfoot = std::make_shared<Cartesian>(model, "r_sole", "world", "RFoot");
  auto com = std::make_shared<CoM>(model);
  auto lwrist = std::make_shared<Cartesian>(model, "l_wrist", "Waist", "LWrist");
  auto rwrist = std::make_shared<Cartesian>(model, "r_wrist", "Waist", "RWrist");
  auto posture = std::make_shared<Postural>(model);
  auto joint_limits = std::make_shared<mot::constraints::velocity::JointLimits>(model, kDt);
  auto velocity_limits = std::make_shared<mot::constraints::velocity::VelocityLimits>(model);
  for (auto* t : {lfoot.get(), rfoot.get(), lwrist.get(), rwrist.get()}) t->setLambda(50.0);
  com->setLambda(50.0);
  posture->setLambda(5.0);

  mot::stack::AutoStack stack(((lfoot + rfoot) / com / (lwrist + rwrist) / posture) << joint_limits << velocity_limits);
  stack.update();
  Solver solver(stack.problem());

  const Eigen::Vector3d com0 = com->reference();
  const int knee_q = model->jointIndexQ("LKneeSag"), knee_v = model->jointIndexV("LKneeSag");
  std::filesystem::create_directories(std::filesystem::path(csv_path).parent_path());
  std::ofstream(std::filesystem::path(csv_path).replace_filename("squat_joints.csv"))
      << "name,q_index,q_min,q_max,v_max\nq_LKneeSag," << knee_q << ',' << model->qMin()[knee_q] << ','
      << model->qMax()[knee_q] << ',' << model->vMax()[knee_v] << '\n';
  std::ofstream csv(csv_path);
  csv << "t,q_LKneeSag,v_LKneeSag,CoM_ref_z,CoM_z,violation,status,solve_us\n";
  int failures = 0;
  for (int k = 0; k <= static_cast<int>(kDuration / kDt); ++k) {
    const double t = k * kDt;
    double rate = 0;
    const double s = ramp(t, rate);
    com->setReference(com0 - Eigen::Vector3d(0, 0, kDepth * s), Eigen::Vector3d(0, 0, -kDepth * rate));
    model->setJointPosition(q);
    model->update();
    // update → solve → afterSolve: a failed cycle brakes (the safe fallback) instead of replaying a stale v
    const auto [status, fallback, us] = stack.step(solver, v);
    if (fallback) ++failures;
    double violation = 0;  // of the position limits, at this cycle's q
    for (int i = 7; i < model->nq(); ++i)
      violation = std::max({violation, q[i] - model->qMax()[i], model->qMin()[i] - q[i]});
    csv << t << ',' << q[knee_q] << ',' << v[knee_v] << ',' << com->reference().z() << ',' << com->actualPosition().z()
        << ',' << violation << ',' << mot::solvers::toString(status) << ',' << us << '\n';
    model->integrate(q, v, kDt, q);
  }
  std::printf("%s: knee %.4f rad at the end (upper limit %.4f), CoM %.4f m (reference %.4f), %d failed solves -> %s\n",
              label, q[knee_q], model->qMax()[knee_q], com->actualPosition().z(), com->reference().z(), failures,
              csv_path.c_str());
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "out";
  const std::string models = argc > 2 ? argv[2] : MOT_MODELS_DIR;
  std::filesystem::create_directories(out);
  const int e = run<mot::solvers::Ehqp>(models, out + "/ehqp/squat.csv", "eHQP");
  const int i = run<mot::solvers::Ihqp>(models, out + "/ihqp/squat.csv", "iHQP");
  return e + i == 0 ? 0 : 1;
}
