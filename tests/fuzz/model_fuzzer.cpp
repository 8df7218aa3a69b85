// libFuzzer harness of the URDF + SRDF model loader, mot::model::loadModel (mot/model/model_interface.h):
// urdfdom and MoT's own parsing (src/model/urdf_description.cpp, srdf.cpp), the MJCF MoT writes from the URDF,
// and MuJoCo's compile of it.
//
// Input: one flag byte (bit 0: LoadOptions::floating_base), then the URDF text, then optionally the separator
// line below and an SRDF text. Both are written to files in the build tree and loaded by path, as users do.
// Asserts: loadModel either returns a model or throws std::invalid_argument (MoT's error for a bad file); any
// other exception, a crash or an ASan/UBSan report is a finding. A model that loads must be usable at its
// neutral configuration: update() works and the mass, every link's pose, the CoM and the mass matrix are
// finite (a NaN in the file must be refused by name, not loaded), and a clone() gives the same poses.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "mot/model/model_interface.h"

namespace {

constexpr std::string_view kSrdfSeparator = "\n<!-- mot-fuzz: srdf -->\n";

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "%s\n", what.c_str());
  std::abort();
}

void write(const std::string& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

// Loads, then checks that the model answers at its neutral configuration.
void check(const mot::model::ModelInterface& model) {
  if (!std::isfinite(model.getMass())) fail("loaded a model of mass " + std::to_string(model.getMass()));
  Eigen::Isometry3d T;
  for (int link = 0; link < static_cast<int>(model.linkNames().size()); ++link) {
    model.getPose(link, T);
    if (!T.matrix().allFinite()) fail("loaded a model whose link '" + model.linkNames()[link] + "' has a non-finite pose");
  }
  Eigen::Vector3d com;
  model.getCOM(com);
  if (model.getMass() > 0 && !com.allFinite()) fail("loaded a model with a non-finite CoM");
  Eigen::MatrixXd M(model.nv(), model.nv());
  model.getInertiaMatrix(M);
  if (!M.allFinite()) fail("loaded a model with a non-finite mass matrix");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string dir = MOT_FUZZ_MODEL_DIR, pid = std::to_string(getpid());
  static const std::string urdf_path = dir + "/input_" + pid + ".urdf", srdf_path = dir + "/input_" + pid + ".srdf";
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  mot::model::LoadOptions options;
  options.floating_base = data[0] & 1;
  const std::size_t separator = text.find(kSrdfSeparator);
  write(urdf_path, text.substr(0, separator));
  if (separator != std::string_view::npos) {
    write(srdf_path, text.substr(separator + kSrdfSeparator.size()));
    options.srdf_path = srdf_path;
  }
  try {
    const auto model = mot::model::loadModel(urdf_path, options);
    model->update();
    check(*model);
    const auto copy = model->clone();
    Eigen::Isometry3d a, b;
    for (int link = 0; link < static_cast<int>(model->linkNames().size()); ++link) {
      model->getPose(link, a);
      copy->getPose(link, b);
      // The same MuJoCo model and state, so the same arithmetic: bitwise equal.
      if (!(a.matrix().array() == b.matrix().array()).all()) fail("clone() moved link '" + model->linkNames()[link] + "'");
    }
  } catch (const std::invalid_argument&) {
    // the named error of a bad file
  } catch (const std::exception& e) {
    fail(std::string("loadModel threw something other than std::invalid_argument: ") + e.what());
  }
  return 0;
}
