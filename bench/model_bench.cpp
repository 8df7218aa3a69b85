// Model update + 4 link Jacobians + CoM Jacobian on COMAN (floating base): MoT beside the same raw
// MuJoCo calls. BM_ModelOverhead interleaves both in one run and reports the ratio (target ≤ 1.15).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "mot/model/mujoco/mujoco_model.h"

namespace {

using mot::model::mujoco::MujocoModel;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

const char* const kLinks[] = {"l_sole", "r_sole", "l_wrist", "r_wrist"};

struct Fixture {
  std::shared_ptr<MujocoModel> model =
      MujocoModel::fromUrdf(std::string(MOT_MODELS_DIR) + "/coman/coman_floating_base.urdf");
  std::vector<Eigen::VectorXd> configurations;
  int links[4];
  Eigen::MatrixXd J, Jc;
  // raw MuJoCo side: its own mjData, row-major outputs as MuJoCo writes them
  mjData* d = mj_makeData(model->mujocoModel());
  RowMatrix jacp, jacr, jacc;

  Fixture() {
    std::mt19937 rng(0);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    for (int k = 0; k < 64; ++k) {
      Eigen::VectorXd q(model->nq());
      model->neutral(q);
      for (int i = 7; i < q.size(); ++i) q[i] = u(rng);
      configurations.push_back(q);
    }
    for (int i = 0; i < 4; ++i) links[i] = model->linkId(kLinks[i]);
    J.resize(6, model->nv());
    Jc.resize(3, model->nv());
    const int nv = model->nv();
    jacp.resize(3, nv);
    jacr.resize(3, nv);
    jacc.resize(3, nv);
  }
  ~Fixture() { mj_deleteData(d); }

  void mot(const Eigen::VectorXd& q) {
    model->setJointPosition(q);
    model->update();
    for (int link : links) {
      model->getJacobian(link, J);
      benchmark::DoNotOptimize(J.data());
    }
    model->getCOMJacobian(Jc);
    benchmark::DoNotOptimize(Jc.data());
  }

  void raw(const Eigen::VectorXd& q) {
    const mjModel* m = model->mujocoModel();
    mju_copy(d->qpos, q.data(), m->nq);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    for (int link : links) {
      mj_jac(m, d, jacp.data(), jacr.data(), d->xpos + 3 * link, link);
      benchmark::DoNotOptimize(jacp.data());
      benchmark::DoNotOptimize(jacr.data());
    }
    mj_jacSubtreeCom(m, d, jacc.data(), 0);
    benchmark::DoNotOptimize(jacc.data());
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_ModelCycle_MoT(benchmark::State& state) {
  auto& f = fixture();
  std::size_t k = 0;
  for (auto _ : state) f.mot(f.configurations[k++ % f.configurations.size()]);
}
BENCHMARK(BM_ModelCycle_MoT)->Unit(benchmark::kMicrosecond);

void BM_ModelCycle_RawMuJoCo(benchmark::State& state) {
  auto& f = fixture();
  std::size_t k = 0;
  for (auto _ : state) f.raw(f.configurations[k++ % f.configurations.size()]);
}
BENCHMARK(BM_ModelCycle_RawMuJoCo)->Unit(benchmark::kMicrosecond);

// Both in one loop, alternating blocks, medians of the block times: the ratio is robust to machine noise.
void BM_ModelOverhead(benchmark::State& state) {
  auto& f = fixture();
  std::vector<double> mot_us, raw_us;
  using clock = std::chrono::steady_clock;
  constexpr int kBlock = 200;
  for (auto _ : state) {
    auto t0 = clock::now();
    for (int i = 0; i < kBlock; ++i) f.mot(f.configurations[static_cast<std::size_t>(i) % f.configurations.size()]);
    auto t1 = clock::now();
    for (int i = 0; i < kBlock; ++i) f.raw(f.configurations[static_cast<std::size_t>(i) % f.configurations.size()]);
    auto t2 = clock::now();
    mot_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / kBlock);
    raw_us.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count() / kBlock);
  }
  auto median = [](std::vector<double> x) {
    std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
    return x[x.size() / 2];
  };
  const double m = median(mot_us), r = median(raw_us);
  state.counters["mot_us"] = m;
  state.counters["raw_mujoco_us"] = r;
  state.counters["ratio"] = m / r;
}
BENCHMARK(BM_ModelOverhead)->Iterations(200)->Unit(benchmark::kMillisecond);

}  // namespace
