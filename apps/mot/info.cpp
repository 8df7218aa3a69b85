// mot info: a model's summary and the time of one model update.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <vector>

#include "command.h"

namespace mot::app {
namespace {

double medianUpdateMicroseconds(mot::model::ModelInterface& model) {
  Eigen::VectorXd q(model.nq());
  model.neutral(q);
  std::vector<double> samples;
  for (int i = 0; i < 2000; ++i) {
    q[model.nq() - 1] = 1e-4 * (i % 10);  // a changing state, as in a control loop
    model.setJointPosition(q);
    const auto t0 = std::chrono::steady_clock::now();
    model.update();
    const auto t1 = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
  return samples[samples.size() / 2];
}

}  // namespace

int info(const std::string& path, const model::LoadOptions& options) {
  auto model = mot::model::loadModel(path, options);
  std::cout << "model        " << model->name() << "  (" << path << ")\n"
            << "base         " << (model->isFloatingBase() ? "floating" : "fixed") << "\n"
            << "dofs         " << model->nu() << " actuated" << (model->isFloatingBase() ? " + 6 floating-base" : "")
            << "\n"
            << "nq / nv      " << model->nq() << " / " << model->nv() << "\n"
            << std::setprecision(6) << "total mass   " << model->getMass() << " kg\n";
  Eigen::Vector3d com;
  model->getCOM(com);
  std::cout << "CoM (q0)     " << com.transpose() << " m\n";
  std::cout << "joints       ";
  for (std::size_t i = 0; i < model->jointNames().size(); ++i) std::cout << (i ? " " : "") << model->jointNames()[i];
  std::cout << "\nframes (" << model->linkNames().size() << ")  ";
  for (std::size_t i = 0; i < model->linkNames().size(); ++i) std::cout << (i ? " " : "") << model->linkNames()[i];
  std::cout << "\n";
  if (!model->srdf().groups.empty()) {
    std::cout << "SRDF groups\n";
    for (const auto& g : model->srdf().groups) {
      std::cout << "  " << std::left << std::setw(22) << g.name << std::right;
      for (const auto& c : g.chains) std::cout << " chain " << c.base_link << " -> " << c.tip_link;
      for (const auto& l : g.links) std::cout << " link " << l;
      for (const auto& j : g.joints) std::cout << " joint " << j;
      for (const auto& s : g.subgroups) std::cout << " group " << s;
      std::cout << "\n";
    }
  }
  std::cout << std::setprecision(3) << "model update " << medianUpdateMicroseconds(*model)
            << " us (median of 2000: kinematics + CoM)\n";
  return 0;
}

}  // namespace mot::app
