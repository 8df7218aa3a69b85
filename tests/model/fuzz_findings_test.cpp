// Regressions of inputs the libFuzzer harness tests/fuzz/model_fuzzer.cpp found in the URDF loader.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mot/model/model_interface.h"

namespace {

// fuzz_model: a collision cylinder without 'length' threw while an Eigen comma initializer was filling the
// shape's size; the unfinished initializer's destructor asserts, so builds with assertions (debug, asan)
// aborted instead of reporting the missing attribute.
TEST(ModelFuzzFindings, CollisionCylinderWithoutLengthIsANamedError) {
  const std::string path = ::testing::TempDir() + "cylinder_without_length.urdf";
  std::ofstream(path) << R"(<robot name="r">
  <link name="base">
    <collision><geometry><cylinder radius="0.1"/></geometry></collision>
  </link>
</robot>
)";
  try {
    mot::model::loadModel(path);
    FAIL() << "loaded";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("needs attribute 'length'"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// The same for a missing model file whose name is too long for the system: a named error, not filesystem_error.
TEST(ModelFuzzFindings, PathTooLongIsANamedError) {
  EXPECT_THROW(mot::model::loadModel(::testing::TempDir() + std::string(300, 'a') + ".urdf"), std::invalid_argument);
}

}  // namespace
