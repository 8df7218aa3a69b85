#include "measurements.h"

#include <algorithm>

namespace mot::io::detail {

namespace vt = mot::tasks::velocity;

Measurements::Measurements(LoadedProblem& p) : p_(p) {
  for (const auto& name : p.taskNames()) {
    auto* task = p.task(name).get();
    if (auto* c = dynamic_cast<vt::CartesianAdmittance*>(task)) {
      auto it = std::find(sensor_links_.begin(), sensor_links_.end(), c->sensorName());
      if (it == sensor_links_.end()) it = sensor_links_.insert(sensor_links_.end(), c->sensorName());
      cartesian_.push_back({c, static_cast<int>(it - sensor_links_.begin())});
    } else if (auto* j = dynamic_cast<vt::JointAdmittance*>(task)) {
      joint_.push_back(j);
    }
  }
  for (const auto& name : p.constraintNames())
    if (auto* t = dynamic_cast<constraints::velocity::TorqueLimits*>(p.constraint(name).get())) {
      Torque entry{t, {}, {}};
      const auto& contacts = p.sim().options.contact_links;
      for (const auto& link : t->wrenchLinks()) {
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
    model.getPose(c.task->sensorLink(), world_T_sensor);
    const model::Vector6d w = wrenchOn(c.task->sensorLink(), t);
    const Eigen::Matrix3d Rt = world_T_sensor.linear().transpose();
    model::Vector6d local;
    local << Rt * w.head<3>(), Rt * w.tail<3>();
    c.task->setMeasuredWrench(local);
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
  model.getNonlinearTerms(h_);
  h_ += model.jointDamping().cwiseProduct(model.getJointVelocity());
  h_ -= tau_;  // what ideal joint torque sensors read, holding the robot against the wrenches
  for (auto* j : joint_)
    j->setMeasuredTorque(j->measurement() == vt::JointAdmittance::Measurement::ExternalTorque ? tau_ : h_);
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
  for (const auto& c : cartesian_) c.task->setMeasuredWrench(simulator.forceTorque(c.sensor_index));
  if (joint_.empty()) return;
  p_.model().getNonlinearTerms(h_);
  h_ += p_.model().jointDamping().cwiseProduct(p_.model().getJointVelocity());
  h_ -= simulator.jointTorque();  // the external-torque estimate, for the tasks that take one
  for (auto* j : joint_)
    j->setMeasuredTorque(j->measurement() == vt::JointAdmittance::Measurement::ExternalTorque ? h_ : simulator.jointTorque());
}

}  // namespace mot::io::detail
