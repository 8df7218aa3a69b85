// A downstream program: loads a URDF through the installed MoT and prints its sizes.
#include <mot/model/model_interface.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  auto model = mot::model::loadModel(argv[1]);
  std::cout << "nq=" << model->nq() << " nv=" << model->nv() << "\n";
  return 0;
}
