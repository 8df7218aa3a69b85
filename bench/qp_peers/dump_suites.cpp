// mot_qp_suite_dump OUT_DIR: writes the engine's two QP suites for bench/qp_peers.py, with the engine's own
// answers and times, so that peers are timed on the same problems in the same run:
//  - the hard suite (tests/common/qp_suite.h: large-norm, LP-like, semi-definite, badly scaled, degenerate,
//    infeasible; n 10–max_n) and the walking-MPC QPs of tests/qp/qp_mpc_test.cpp (n 16–384);
//  - OUT_DIR/suites.bin: every matrix and vector, float64, row-major, one after the other;
//  - OUT_DIR/suites.json: per problem its name, family, n, m, whether it is feasible by construction, where each
//    array starts in suites.bin, and per accuracy (1e-9, 1e-6, 1e-3) the engine's status, whether the
//    independent judge accepts its answer (common/qp_suite.h) and its median time over repeated cold solves.
// The engine runs as the tests run it: absolute tolerances at the accuracy, no warm start.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "common/qp_suite.h"
#include "mot/qp/solver.h"

namespace {

using mot::testing::DenseQp;

struct Writer {
  std::ofstream bin;
  std::size_t offset = 0;  // in doubles
  nlohmann::json add(const Eigen::MatrixXd& m) {
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
    bin.write(reinterpret_cast<const char*>(r.data()), static_cast<std::streamsize>(sizeof(double) * r.size()));
    nlohmann::json j = {{"offset", offset}, {"shape", {r.rows(), r.cols()}}};
    offset += static_cast<std::size_t>(r.size());
    return j;
  }
};

nlohmann::json engineAnswers(const DenseQp& qp, bool feasible) {
  nlohmann::json out = nlohmann::json::object();
  for (const double accuracy : {1e-9, 1e-6, 1e-3}) {
    mot::qp::Solver solver;
    solver.settings().warm_start = false;
    solver.settings().absolute_tolerances = true;
    solver.settings().feasibility_tolerance = accuracy;
    solver.settings().optimality_tolerance = accuracy;
    solver.settings().max_iterations = 10000;
    solver.resize(qp.n(), qp.m());
    std::vector<double> times;
    mot::qp::Status status{};
    double spent = 0;
    while (times.size() < 3 || (spent < 0.05 && times.size() < 50)) {
      const auto t0 = std::chrono::steady_clock::now();
      status = solver.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      times.push_back(s * 1e6);
      spent += s;
    }
    std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
    bool accepted = false;
    double objective = 0;
    if (status == mot::qp::Status::Optimal) {
      const Eigen::VectorXd z = qp.l.size() > 0 ? Eigen::VectorXd(solver.boundMultipliers()) : Eigen::VectorXd::Zero(qp.n());
      const auto r = mot::testing::judge(qp, solver.solution(), solver.rowMultipliers(), z);
      accepted = feasible && r.within(accuracy);
      objective = 0.5 * solver.solution().dot(qp.H * solver.solution()) + qp.g.dot(solver.solution());
    }
    char key[16];
    std::snprintf(key, sizeof key, "%.0e", accuracy);
    out[key] = {{"status", mot::qp::toString(status)},
                {"accepted", accepted},
                {"objective", objective},
                {"time_us", times[times.size() / 2]}};
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: mot_qp_suite_dump OUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  Writer w{std::ofstream(dir + "/suites.bin", std::ios::binary)};
  nlohmann::json problems = nlohmann::json::array();
  auto add = [&](const std::string& name, const std::string& family, const DenseQp& qp, bool feasible) {
    nlohmann::json p = {{"name", name}, {"family", family}, {"n", qp.n()}, {"m", qp.m()}, {"feasible", feasible}};
    p["H"] = w.add(qp.H);
    p["g"] = w.add(qp.g);
    p["A"] = w.add(qp.A);
    p["lA"] = w.add(qp.lA);
    p["uA"] = w.add(qp.uA);
    p["l"] = w.add(qp.l);
    p["u"] = w.add(qp.u);
    p["mot"] = engineAnswers(qp, feasible);
    problems.push_back(std::move(p));
    std::fprintf(stderr, "\r%zu problems", problems.size());
  };
  const auto suite = mot::testing::hardQpSuite(2026, 40, 120);
  for (std::size_t k = 0; k < suite.size(); ++k)
    add(suite[k].family + "_" + std::to_string(k), suite[k].family, suite[k].qp, suite[k].feasible);
  std::mt19937 rng(1);  // the MPC QPs of tests/qp/qp_mpc_test.cpp, in its order
  for (int N : {8, 16, 32, 64, 96, 128, 192})
    for (int variant = 0; variant < 6; ++variant)
      add("mpc_N" + std::to_string(N) + "_v" + std::to_string(variant), "walking_mpc",
          mot::testing::walkingMpcQp(N, variant, rng), true);
  std::fprintf(stderr, "\n");
  std::ofstream(dir + "/suites.json") << problems.dump(1);
  return w.bin.good() ? 0 : 1;
}
