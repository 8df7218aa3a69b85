// The founding paper's whole-body velocity IK: COMAN (floating base) squats 0.2 m.
//
//     ((LFoot + RFoot) / CoM / (LWrist + RWrist) / Posture) << JointLimits << VelocityLimits
//
// (examples/squat_paper.h builds it) feet fixed in the world, CoM lowered 0.2 m over 4 s (then held 1 s),
// wrists kept w.r.t. the Waist, posture last; 1 kHz. eHQP ignores the limits: it tracks the CoM and drives the knees past their upper limit.
// iHQP keeps every joint inside its limits and pays in CoM tracking. Writes OUT/{ehqp,ihqp}/squat.csv and
// squat_joints.csv in the layout of `mot run` logs, so that examples/plot_squat.py plots either.
//
//     squat_paper [OUT_DIR] [MODELS_DIR] && /usr/bin/python3 examples/plot_squat.py OUT_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "mot/solvers/ehqp.h"
#include "mot/solvers/ihqp.h"
#include "squat_paper.h"

namespace {

constexpr double kDuration = 5.0;

template <class Solver>
int run(const std::string& models, const std::string& csv_path, const char* label) {
  mot::examples::PaperSquat squat(models);  // the stack (examples/squat_paper.h), built at the crouched start
  constexpr double kDt = mot::examples::PaperSquat::kDt;
  auto& model = squat.model;
  auto& com = squat.com;
  Eigen::VectorXd q = squat.q0, v = Eigen::VectorXd::Zero(model->nv());
  Solver solver(squat.stack->problem());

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
    squat.setTime(t);
    model->setJointPosition(q);
    model->update();
    // update → solve → afterSolve: a failed cycle brakes (the safe fallback) instead of replaying a stale v
    const auto [status, fallback, us] = squat.stack->step(solver, v);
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
