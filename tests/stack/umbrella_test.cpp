// mot/mot.h includes every public header of the folders it stands for, so that a new task or constraint
// cannot be left out of it; and it compiles on its own (this file includes it first).
#include "mot/mot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "common/test_utils.h"

TEST(Umbrella, IncludesEveryHeaderOfItsFolders) {
  namespace fs = std::filesystem;
  const std::string umbrella = mot::testing::readText(std::string(MOT_SOURCE_DIR) + "/include/mot/mot.h");
  const fs::path include = fs::path(MOT_SOURCE_DIR) / "include";
  int checked = 0;
  for (const char* folder : {"model", "force", "tasks", "constraints", "dynamics", "stack", "solvers"})
    for (const auto& entry : fs::recursive_directory_iterator(include / "mot" / folder)) {
      if (entry.path().extension() != ".h") continue;
      const std::string header = fs::relative(entry.path(), include).generic_string();
      if (header.starts_with("mot/model/mujoco/")) continue;  // the backend: its own header, by design
      ++checked;
      EXPECT_NE(umbrella.find("#include \"" + header + "\""), std::string::npos) << header << " is not in mot/mot.h";
    }
  EXPECT_GT(checked, 60);
}
