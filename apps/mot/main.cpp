// The `mot` command. Subcommands:
//   mot info MODEL [--srdf SRDF] [--floating-base]   model summary and the time of one model update
#include <algorithm>
#include <chrono>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "mot/model/model_interface.h"

namespace {

int usage(std::ostream& out, int code) {
  out << "usage: mot info MODEL.urdf|MODEL.xml [--srdf FILE.srdf] [--floating-base]\n";
  return code;
}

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

int info(int argc, char** argv) {
  if (argc < 1) return usage(std::cerr, 2);
  std::string path = argv[0];
  mot::model::LoadOptions options;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--srdf") && i + 1 < argc) options.srdf_path = argv[++i];
    else if (!std::strcmp(argv[i], "--floating-base")) options.floating_base = true;
    else return usage(std::cerr, 2);
  }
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(std::cerr, 2);
  const std::string command = argv[1];
  try {
    if (command == "info") return info(argc - 2, argv + 2);
    if (command == "--help" || command == "-h") return usage(std::cout, 0);
    std::cerr << "mot: unknown command '" << command << "'\n";
    return usage(std::cerr, 2);
  } catch (const std::exception& e) {
    std::cerr << "mot: " << e.what() << "\n";
    return 1;
  }
}
