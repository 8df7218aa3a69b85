// Model update (kinematics + CoM) on the shipped robots, interleaved in one run so that their ratio is
// measured under the same load: COMAN (URDF, floating base) beside Unitree G1 (Menagerie's MJCF, 37 joints)
// and Talos (example-robot-data URDF, 32 joints, fixed-joint sensor frames merged). Medians and tails per robot.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "mot/model/mujoco/mujoco_model.h"

namespace {

using mot::model::mujoco::MujocoModel;

struct Robot {
  const char* name;
  std::shared_ptr<MujocoModel> model;
  std::vector<Eigen::VectorXd> configurations;
  std::vector<double> us;
};

Robot robot(const char* name, std::shared_ptr<MujocoModel> model) {
  Robot r{name, std::move(model), {}, {}};
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int k = 0; k < 64; ++k) {
    Eigen::VectorXd q(r.model->nq());
    r.model->neutral(q);
    for (int i = r.model->isFloatingBase() ? 7 : 0; i < q.size(); ++i) q[i] = u(rng);
    r.configurations.push_back(q);
  }
  return r;
}

double quantile(std::vector<double> x, double p) {
  const auto k = static_cast<std::size_t>(p * static_cast<double>(x.size() - 1));
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k), x.end());
  return x[k];
}

void BM_ModelUpdateRobots(benchmark::State& state) {
  const std::string models = MOT_MODELS_DIR;
  mot::model::LoadOptions floating;
  floating.floating_base = true;
  std::vector<Robot> robots;
  robots.push_back(robot("coman", MujocoModel::fromUrdf(models + "/coman/coman_floating_base.urdf")));
  robots.push_back(robot("g1", MujocoModel::fromMjcf(models + "/menagerie/unitree_g1/g1.xml")));
  robots.push_back(robot("talos", MujocoModel::fromUrdf(models + "/example-robot-data/robots/talos_data/robots/talos_reduced.urdf", floating)));
  using clock = std::chrono::steady_clock;
  constexpr int kBlock = 100;
  for (auto _ : state)
    for (auto& r : robots) {
      const auto t0 = clock::now();
      for (int i = 0; i < kBlock; ++i) {
        r.model->setJointPosition(r.configurations[static_cast<std::size_t>(i) % r.configurations.size()]);
        r.model->update();
      }
      r.us.push_back(std::chrono::duration<double, std::micro>(clock::now() - t0).count() / kBlock);
    }
  for (const auto& r : robots) {
    const std::string n = r.name;
    state.counters[n + "_median_us"] = quantile(r.us, 0.5);
    state.counters[n + "_p99_us"] = quantile(r.us, 0.99);
    state.counters[n + "_max_us"] = quantile(r.us, 1.0);
  }
  state.counters["g1_over_coman"] = quantile(robots[1].us, 0.5) / quantile(robots[0].us, 0.5);
}
BENCHMARK(BM_ModelUpdateRobots)->Iterations(500)->Unit(benchmark::kMillisecond);

}  // namespace
