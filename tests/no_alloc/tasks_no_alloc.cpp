// Tasks, constraints and AutoStack allocate nothing in update() once constructed.
#include <gtest/gtest.h>

#include <random>

#include "common/alloc_counter.h"
#include "common/test_utils.h"
#include "mot/constraints/velocity/cartesian_position.h"
#include "mot/constraints/velocity/cartesian_velocity.h"
#include "mot/constraints/velocity/com_velocity.h"
#include "mot/constraints/velocity/convex_hull.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/constant.h"
#include "mot/tasks/velocity/angular_momentum.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/gaze.h"
#include "mot/tasks/velocity/linear_momentum.h"
#include "mot/tasks/velocity/manipulability.h"
#include "mot/tasks/velocity/minimum_acceleration.h"
#include "mot/tasks/velocity/minimum_effort.h"
#include "mot/tasks/velocity/minimum_velocity.h"
#include "mot/tasks/velocity/postural.h"

using namespace mot;
using Eigen::VectorXd;

TEST(TasksNoAlloc, AutoStackUpdateOnComan) {
  auto model = model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"),
                                mot::testing::loadOptions(true, mot::testing::modelPath("coman/coman_floating_base.srdf")));
  std::mt19937 rng(40);
  VectorXd q = mot::testing::randomConfiguration(*model, rng);
  model->setJointPosition(q);
  model->update();
  using namespace mot::tasks::velocity;
  namespace cv = mot::constraints::velocity;
  const double dt = 0.01;
  auto lfoot = std::make_shared<Cartesian>(model, "l_sole", "world", "lfoot");
  auto rfoot = std::make_shared<Cartesian>(model, "r_sole", "world", "rfoot");
  rfoot->setOffset(Eigen::Vector3d(0.01, 0, 0));
  auto com = std::make_shared<CoM>(model);
  auto lwrist = std::make_shared<Cartesian>(model, "l_wrist", "Waist", "lwrist");
  lwrist->setBodyFrame(true);
  auto rwrist = std::make_shared<Cartesian>(model, "r_wrist", "DWYTorso", "rwrist");
  auto posture = std::make_shared<Postural>(model);
  posture->setActiveJointsMask(std::vector<bool>(static_cast<std::size_t>(model->nv()), true));
  auto gaze = std::make_shared<Gaze>(model, "gaze");
  auto angular = std::make_shared<AngularMomentum>(model);
  auto linear = std::make_shared<LinearMomentum>(model);
  auto minvel = std::make_shared<MinimumVelocity>(model);
  auto minacc = std::make_shared<MinimumAcceleration>(model);
  auto effort = std::make_shared<MinimumEffort>(model);
  auto manip = std::make_shared<Manipulability>(model, "l_wrist", "Waist", "manip");
  auto jl = std::make_shared<cv::JointLimits>(model, dt);
  auto vl = std::make_shared<cv::VelocityLimits>(model);
  model::Vector6d tmax = model::Vector6d::Constant(1.0);
  auto cvel = std::make_shared<cv::CartesianVelocity>(model, "l_wrist", tmax, "Waist", "cvel");
  auto comv = std::make_shared<cv::CoMVelocity>(model, Eigen::Vector3d::Constant(0.1));
  Eigen::MatrixXd N(1, 3);
  N << 0, 0, 1;
  auto plane = std::make_shared<cv::CartesianPosition>(model, "l_wrist", N, VectorXd::Constant(1, 2.0), dt, "world", 1.0, "plane");
  const std::vector<std::string> feet = {"l_foot_upper_right_link", "l_foot_upper_left_link", "l_foot_lower_right_link",
                                         "l_foot_lower_left_link",  "r_foot_upper_right_link", "r_foot_upper_left_link",
                                         "r_foot_lower_right_link", "r_foot_lower_left_link"};
  auto hull = std::make_shared<cv::ConvexHull>(model, feet, dt, 0.01);
  auto stack = ((lfoot + rfoot) / (com << hull) / (0.5 * lwrist + rwrist % Rows{0, 1, 2}) / (gaze + angular + linear) /
                (posture + effort + manip) / (minvel + 0.1 * minacc)) <<
               jl << vl << (cvel + comv) << plane << lfoot;
  stack::AutoStack as(stack);
  as.update();  // warm-up

  VectorXd x = VectorXd::Zero(model->nv());
  for (int k = 0; k < 3; ++k) {
    q = mot::testing::randomConfiguration(*model, rng);
    model->setJointPosition(q);
    model->update();
    minacc->setPreviousSolution(x);
    std::size_t count = 0;
    {
      mot::testing::AllocationCounter counter;
      as.update();
      volatile double cost = as.computeCost(0, x) + as.constraintViolation(x);
      (void)cost;
      count = counter.count();
    }
    EXPECT_EQ(count, 0u) << "cycle " << k;
    EXPECT_TRUE(as.problem().levels[4].b.allFinite());
  }
}
