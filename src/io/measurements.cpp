#include "measurements.h"

#include <algorithm>

namespace mot::io::detail {

namespace {

// bias = h + D v, the torques the joints need at q̈ = 0 (mot/dynamics/equations_of_motion.h's), into `out`.
void biasTorques(const model::ModelInterface& model, Eigen::VectorXd& out) {
  model.getNonlinearTerms(out);
  out += model.jointDamping().cwiseProduct(model.getJointVelocity());
}

}  // namespace

Measurements::Measurements(LoadedProblem& p) : p_(p) {
  for (const auto& name : p.taskNames()) {
    auto* task = p.task(name).get();
    const tasks::Sensor sensor = task->sensor();
    switch (sensor.kind) {
      case tasks::Sensor::Kind::ForceTorque: {
        auto it = std::find(sensor_links_.begin(), sensor_links_.end(), sensor.link_name);
        if (it == sensor_links_.end()) it = sensor_links_.insert(sensor_links_.end(), sensor.link_name);
        cartesian_.push_back({task, sensor.link, static_cast<int>(it - sensor_links_.begin())});
        break;
      }
      case tasks::Sensor::Kind::JointTorque:
      case tasks::Sensor::Kind::ExternalJointTorque:
        joint_.push_back({task, sensor.kind == tasks::Sensor::Kind::ExternalJointTorque});
        break;
      case tasks::Sensor::Kind::None:
        break;
    }
  }
  for (const auto& name : p.constraintNames()) {
    auto* c = p.constraint(name).get();
    if (c->externalWrenchLinks().empty()) continue;
    Torque entry{c, {}, {}};
    const auto& contacts = p.sim().options.contact_links;
    for (const auto& link : c->externalWrenchLinks()) {
      const auto it = std::find(contacts.begin(), contacts.end(), link);
      entry.contact.push_back(it == contacts.end() ? -1 : static_cast<int>(it - contacts.begin()));
      entry.link.push_back(p.model().linkId(link));
    }
    torque_.push_back(std::move(entry));
  }
  for (const auto& w : p.run().external_wrenches) wrench_links_.push_back(p.model().linkId(w.link));
  J_.setZero(6, p.model().nv());
  tau_.setZero(p.model().nv());
  h_.setZero(p.model().nv());
}

std::vector<std::string> Measurements::sensorLinks() const { return sensor_links_; }

model::Vector6d Measurements::wrenchOn(int link, double t) const {
  const auto& wrenches = p_.run().external_wrenches;
  model::Vector6d sum = model::Vector6d::Zero();
  for (std::size_t k = 0; k < wrenches.size(); ++k)
    if (wrench_links_[k] == link && wrenches[k].activeAt(t)) sum += wrenches[k].wrench;
  return sum;
}

void Measurements::readIdeal(double t) {
  if (!any()) return;
  const auto& model = p_.model();
  for (const auto& c : cartesian_) {
    // The wrenches on the sensor's link, about the sensor's origin, in its frame.
    Eigen::Isometry3d world_T_sensor;
    model.getPose(c.sensor_link, world_T_sensor);
    const model::Vector6d w = wrenchOn(c.sensor_link, t);
    const Eigen::Matrix3d Rt = world_T_sensor.linear().transpose();
    model::Vector6d local;
    local << Rt * w.head<3>(), Rt * w.tail<3>();
    c.task->setSensed(local);
  }
  for (const auto& tl : torque_)
    for (std::size_t i = 0; i < tl.link.size(); ++i) tl.constraint->setExternalWrench(static_cast<int>(i), wrenchOn(tl.link[i], t));
  if (joint_.empty()) return;
  const auto& wrenches = p_.run().external_wrenches;
  tau_.setZero();  // Σ Jᵀ w
  for (std::size_t i = 0; i < wrenches.size(); ++i) {
    if (!wrenches[i].activeAt(t)) continue;
    model.getJacobian(wrench_links_[i], J_);
    tau_.noalias() += J_.transpose() * wrenches[i].wrench;
  }
  biasTorques(model, h_);
  h_ -= tau_;  // what ideal joint torque sensors read, holding the robot against the wrenches
  for (const auto& j : joint_) j.task->setSensed(j.external ? tau_ : h_);
}

void Measurements::applyTo(sim::Simulator& simulator, double t) const {
  const auto& wrenches = p_.run().external_wrenches;
  // Once per link, the sum of its entries (several may share one).
  for (std::size_t i = 0; i < wrenches.size(); ++i)
    if (std::find(wrench_links_.begin(), wrench_links_.begin() + static_cast<std::ptrdiff_t>(i), wrench_links_[i]) ==
        wrench_links_.begin() + static_cast<std::ptrdiff_t>(i))
      simulator.setExternalWrench(wrenches[i].link, wrenchOn(wrench_links_[i], t));
}

void Measurements::readSimulator(const sim::Simulator& simulator) {
  for (const auto& t : torque_)
    for (std::size_t i = 0; i < t.contact.size(); ++i) {
      if (t.contact[i] < 0) continue;
      // The simulator's wrench is in the link's frame, at its origin: rotate it to world axes.
      const auto& R = simulator.contactPose(t.contact[i]).linear();
      const auto& w = simulator.contactWrench(t.contact[i]);
      model::Vector6d world;
      world << R * w.head<3>(), R * w.tail<3>();
      t.constraint->setExternalWrench(static_cast<int>(i), world);
    }
  for (const auto& c : cartesian_) c.task->setSensed(simulator.forceTorque(c.sensor_index));
  if (joint_.empty()) return;
  biasTorques(p_.model(), h_);
  h_ -= simulator.jointTorque();  // the external-torque estimate, for the tasks that take one
  for (const auto& j : joint_) j.task->setSensed(j.external ? h_ : simulator.jointTorque());
}

}  // namespace mot::io::detail
