#pragma once
// What a closed loop of a problem file gives its admittance tasks each cycle (mot run, mot sim), and the
// run's external wrenches (run.external_wrenches). Private to src/io.
//
//  - mot run (no physics): ideal sensors of the wrenches active at t. A CartesianAdmittance reads the
//    wrenches on its sensor link, in the sensor's frame; a JointAdmittance reads τ_m = h − Σ Jᵀ w (ideal joint
//    torque sensors holding the robot against them; external_torque: Σ Jᵀ w). Wrenches on other links touch
//    no sensor: a kinematic run has nothing else they could move. A TorqueLimits gets the wrenches on its
//    links.
//  - mot sim: the wrenches are applied to MuJoCo's bodies; a CartesianAdmittance reads the simulator's
//    force-torque sensor at its sensor link, a JointAdmittance the servo torques (external_torque: the
//    simulator's h − τ_servo as that estimate); a TorqueLimits gets the simulator's contact wrench of each
//    of its links that is one of sim.contacts (in world axes; the others stay 0).
// The tasks and constraints say what they read (Task::sensor, Constraint::externalWrenchLinks). No allocation
// per cycle.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mot/io/problem_file.h"
#include "mot/sim/simulator.h"

namespace mot::io::detail {

class Measurements {
 public:
  explicit Measurements(LoadedProblem& problem);
  /// Whether any task reads a measurement (else every call below does nothing).
  bool any() const { return !cartesian_.empty() || !joint_.empty() || !torque_.empty(); }
  /// The links whose force-torque sensor the simulator must have (the CartesianAdmittance tasks' sensors).
  std::vector<std::string> sensorLinks() const;

  /// mot run, after model.update() at this cycle's state and before the stack's update.
  void readIdeal(double t);
  /// mot sim: the run's wrenches active at t onto the simulator (before its step).
  void applyTo(sim::Simulator& simulator, double t) const;
  /// mot sim, after model.update() at the measured state and before the stack's update.
  void readSimulator(const sim::Simulator& simulator);

 private:
  /// The sum of the run's wrenches on `link` active at t (world axes, about the link's origin).
  model::Vector6d wrenchOn(int link, double t) const;

  struct Cartesian {  // a task that reads a force-torque sensor (Sensor::Kind::ForceTorque)
    tasks::Task* task;
    int sensor_link;   // its link id
    int sensor_index;  // in the simulator's force-torque sensors (sensorLinks() order)
  };
  struct Joint {  // a task that reads the joint torques, or the external torques' estimate
    tasks::Task* task;
    bool external;
  };
  LoadedProblem& p_;
  std::vector<Cartesian> cartesian_;
  std::vector<Joint> joint_;
  struct Torque {  // a constraint that reads the external wrenches on its links
    constraints::Constraint* constraint;
    std::vector<int> contact;  // per wrench link: its index among the simulator's contacts, or −1
    std::vector<int> link;     // per wrench link: its link id
  };
  std::vector<Torque> torque_;
  std::vector<int> wrench_links_;  // per external wrench: its link id
  std::vector<std::string> sensor_links_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd tau_, h_;
};

}  // namespace mot::io::detail
