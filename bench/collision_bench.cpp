// SelfCollision on COMAN: every pair left after the SRDF filter, distances (closed form for the fitted capsules,
// FCL for the feet boxes) and the rows' point Jacobians, per control cycle; beside it, in the same run, the
// model update it follows. The arm moves a little every cycle, as in a control loop.
#include <chrono>

#include "common/test_utils.h"
#include "cycle_stats.h"
#include "mot/constraints/velocity/self_collision.h"

namespace {

using mot::bench::reportCycles;

struct Scene {
  std::shared_ptr<mot::model::ModelInterface> model;
  std::unique_ptr<mot::collision::RobotGeometry> geometry;
  Eigen::VectorXd q;
  Scene() {
    const std::string urdf = mot::testing::modelPath("coman/coman_floating_base.urdf");
    model = mot::model::loadModel(urdf, mot::testing::loadOptions(true, mot::testing::modelPath("coman/coman_floating_base.srdf")));
    q = mot::model::qOf(*model, {{"LKneeSag", 0.4}, {"RKneeSag", 0.4}, {"LShSag", -0.3}, {"LElbj", -0.9}, {"RElbj", -0.9}});
    q = mot::model::qOf(*model, {{"base_qw", 1.0}}, q);
    model->setJointPosition(q);
    model->update();
    geometry = std::make_unique<mot::collision::RobotGeometry>(*model, urdf);
  }
  void step(int k) {
    q[model->jointIndexQ("LElbj")] = -0.9 + 0.3 * std::sin(1e-3 * k);
    model->setJointPosition(q);
  }
};

void BM_SelfCollisionUpdate(benchmark::State& state) {
  Scene s;
  mot::constraints::velocity::SelfCollision self(s.model, *s.geometry, {}, {}, {}, false, "self");
  std::vector<double> us;
  int k = 0;
  for (auto _ : state) {
    s.step(k++);
    s.model->update();
    const auto t0 = std::chrono::steady_clock::now();
    self.update();
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  reportCycles(state, us);
  state.counters["link_pairs"] = self.linkPairs();
  state.counters["shape_pairs"] = self.pairs();
  state.counters["rows_used"] = std::min(self.withinInfluence(), self.rows());
}

void BM_ModelUpdateBeside(benchmark::State& state) {
  Scene s;
  std::vector<double> us;
  int k = 0;
  for (auto _ : state) {
    s.step(k++);
    const auto t0 = std::chrono::steady_clock::now();
    s.model->update();
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  reportCycles(state, us);
}

}  // namespace

BENCHMARK(BM_SelfCollisionUpdate)->Unit(benchmark::kMicrosecond)->Iterations(10000)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_ModelUpdateBeside)->Unit(benchmark::kMicrosecond)->Iterations(10000)->Repetitions(3)->ReportAggregatesOnly(true);
