#pragma once
// A fixture that fails on any MuJoCo warning emitted during a test (MuJoCo's test/fixture.h habit).
#include <gtest/gtest.h>

#include "mot/model/mujoco/mujoco_model.h"

namespace mot::testing {

class ModelTest : public ::testing::Test {
 protected:
  void SetUp() override { warnings_ = mot::model::mujoco::MujocoModel::warningCount(); }
  void TearDown() override {
    EXPECT_EQ(mot::model::mujoco::MujocoModel::warningCount(), warnings_)
        << "MuJoCo warned: " << mot::model::mujoco::MujocoModel::lastWarning();
  }

 private:
  std::size_t warnings_ = 0;
};

}  // namespace mot::testing
