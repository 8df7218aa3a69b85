#include "mot/model/model_interface.h"

#include "mot/common/warnings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mot/common/math.h"
#include "mot/common/names.h"

namespace mot::model {

namespace {

std::string sizeMessage(const char* what, Eigen::Index rows, Eigen::Index cols, int want_rows, int want_cols) {
  return std::string(what) + ": expected a " + std::to_string(want_rows) + " x " + std::to_string(want_cols) +
         " output, got " + std::to_string(rows) + " x " + std::to_string(cols);
}

}  // namespace

void ModelInterface::initialize(std::string name, bool floating_base, int nq, int nv,
                                std::vector<std::string> link_names, std::vector<std::string> joint_names,
                                std::vector<int> joint_q_index, std::vector<int> joint_v_index, double mass,
                                const Eigen::Vector3d& gravity) {
  if (joint_names.size() != joint_q_index.size() || joint_names.size() != joint_v_index.size())
    throw std::logic_error("ModelInterface::initialize: joint tables of different sizes");
  name_ = std::move(name);
  floating_base_ = floating_base;
  nq_ = nq;
  nv_ = nv;
  link_names_ = std::move(link_names);
  joint_names_ = std::move(joint_names);
  joint_q_index_ = std::move(joint_q_index);
  joint_v_index_ = std::move(joint_v_index);
  mass_ = mass;
  gravity_ = gravity;
  v_to_joint_.assign(static_cast<std::size_t>(nv), 0);
  for (std::size_t j = 0; j < joint_names_.size(); ++j) {
    const int end = j + 1 < joint_names_.size() ? joint_v_index_[j + 1] : nv;
    for (int i = joint_v_index_[j]; i < end; ++i) v_to_joint_[static_cast<std::size_t>(i)] = static_cast<int>(j);
  }
  // Coordinate names: the base's by axis, a 1-DoF joint's by the joint, other multi-coordinate joints numbered.
  q_names_.assign(static_cast<std::size_t>(nq), "");
  v_names_.assign(static_cast<std::size_t>(nv), "");
  for (std::size_t j = 0; j < joint_names_.size(); ++j) {
    const int q_end = j + 1 < joint_names_.size() ? joint_q_index_[j + 1] : nq;
    const int v_end = j + 1 < joint_names_.size() ? joint_v_index_[j + 1] : nv;
    const bool base = floating_base_ && j == 0;
    static const char* base_q[] = {"base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz"};
    static const char* base_v[] = {"base_x", "base_y", "base_z", "base_wx", "base_wy", "base_wz"};
    for (int i = joint_q_index_[j]; i < q_end; ++i)
      q_names_[static_cast<std::size_t>(i)] = base ? base_q[i - joint_q_index_[j]]
                                              : q_end - joint_q_index_[j] == 1 ? joint_names_[j]
                                                                               : joint_names_[j] + "_" + std::to_string(i - joint_q_index_[j]);
    for (int i = joint_v_index_[j]; i < v_end; ++i)
      v_names_[static_cast<std::size_t>(i)] = base ? base_v[i - joint_v_index_[j]]
                                              : v_end - joint_v_index_[j] == 1 ? joint_names_[j]
                                                                               : joint_names_[j] + "_" + std::to_string(i - joint_v_index_[j]);
  }
  const double inf = std::numeric_limits<double>::infinity();
  q_min_.setConstant(nq, -inf);
  q_max_.setConstant(nq, inf);
  v_max_.setConstant(nv, inf);
  effort_max_.setConstant(nv, inf);
  damping_.setZero(nv);
  q_.resize(nq);
  v_.setZero(nv);
  J_scratch_a_.setZero(6, nv);
  J_scratch_b_.setZero(6, nv);
}

int ModelInterface::linkId(std::string_view link) const { return findNameOrThrow(link, link_names_, "link"); }

int ModelInterface::jointIndexQ(std::string_view joint) const {
  return joint_q_index_[static_cast<std::size_t>(findNameOrThrow(joint, joint_names_, "joint"))];
}

int ModelInterface::jointIndexV(std::string_view joint) const {
  return joint_v_index_[static_cast<std::size_t>(findNameOrThrow(joint, joint_names_, "joint"))];
}

void ModelInterface::checkVector(const Eigen::Ref<const Eigen::VectorXd>& x, int size, const char* what) const {
  if (x.size() != size)
    throw std::invalid_argument(std::string(what) + ": expected size " + std::to_string(size) + " for model '" +
                                name_ + "', got " + std::to_string(x.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) {
      // The coordinate's name when the vector is one of q (nq) or v (nv): the user knows joints, not indices.
      const auto k = static_cast<std::size_t>(i);
      const std::string* name = size == nq() && k < q_names_.size()   ? &q_names_[k]
                                : size == nv() && k < v_names_.size() ? &v_names_[k]
                                                                      : nullptr;
      throw std::invalid_argument(std::string(what) + ": element " + std::to_string(i) +
                                  (name ? " ('" + *name + "')" : std::string()) + " is " +
                                  (std::isnan(x[i]) ? "NaN" : "infinite"));
    }
}

void ModelInterface::checkMatrix(const Eigen::Ref<Eigen::MatrixXd>& M, int rows, int cols, const char* what) const {
  if (M.rows() != rows || M.cols() != cols) throw std::invalid_argument(sizeMessage(what, M.rows(), M.cols(), rows, cols));
}

void ModelInterface::checkUpdated(const char* what) const {
  if (!updated_)
    throw std::logic_error(std::string(what) + ": the state changed (or was never set) since the last update(); "
                           "call update() before querying");
}

void ModelInterface::checkLink(int link, const char* what) const {
  checkUpdated(what);
  if (link < 0 || link >= static_cast<int>(link_names_.size()))
    throw std::invalid_argument(std::string(what) + ": link id " + std::to_string(link) + " out of range [0, " +
                                std::to_string(link_names_.size()) + ")");
}

std::shared_ptr<ModelInterface> ModelInterface::clone() const {
  std::shared_ptr<ModelInterface> copy = doClone();
  copy->q_min_ = q_min_;
  copy->q_max_ = q_max_;
  copy->v_max_ = v_max_;
  copy->effort_max_ = effort_max_;
  copy->damping_ = damping_;
  copy->srdf_ = srdf_;
  copy->ft_sensors_ = ft_sensors_;
  copy->load_warnings_ = load_warnings_;
  if (q_.size() == nq_) copy->setJointPosition(q_);
  if (v_.size() == nv_) copy->setJointVelocity(v_);
  if (updated_) copy->update();
  return copy;
}

void ModelInterface::setJointPosition(const Eigen::Ref<const Eigen::VectorXd>& q) {
  checkVector(q, nq_, "setJointPosition");
  if (floating_base_ && q.segment<4>(3).norm() < 1e-9)
    throw std::invalid_argument("setJointPosition: the floating-base quaternion q[3..6] is zero");
  q_ = q;
  updated_ = false;
}

void ModelInterface::setJointVelocity(const Eigen::Ref<const Eigen::VectorXd>& v) {
  checkVector(v, nv_, "setJointVelocity");
  v_ = v;
  updated_ = false;
}

void ModelInterface::update() {
  if (q_.size() != nq_) throw std::logic_error("update: setJointPosition was never called");
  doUpdate();
  updated_ = true;
}

void ModelInterface::getPose(int link, Eigen::Isometry3d& world_T_link) const {
  checkLink(link, "getPose");
  doPose(link, world_T_link);
}

void ModelInterface::getPose(int link, int base, Eigen::Isometry3d& base_T_link) const {
  checkLink(link, "getPose");
  checkLink(base, "getPose (base)");
  Eigen::Isometry3d world_T_link, world_T_base;
  doPose(link, world_T_link);
  doPose(base, world_T_base);
  base_T_link = world_T_base.inverse(Eigen::Isometry) * world_T_link;
}

void ModelInterface::getJacobian(int link, Eigen::Ref<Eigen::MatrixXd> J) const {
  getJacobian(link, Eigen::Vector3d::Zero(), J);
}

void ModelInterface::getJacobian(int link, const Eigen::Vector3d& offset, Eigen::Ref<Eigen::MatrixXd> J) const {
  checkLink(link, "getJacobian");
  checkMatrix(J, 6, nv_, "getJacobian");
  Eigen::Isometry3d T;
  doPose(link, T);
  doPointJacobian(link, T * offset, J);
}

void ModelInterface::getRelativeJacobian(int link, int base, Eigen::Ref<Eigen::MatrixXd> J) const {
  checkLink(link, "getRelativeJacobian");
  checkLink(base, "getRelativeJacobian (base)");
  checkMatrix(J, 6, nv_, "getRelativeJacobian");
  Eigen::Isometry3d T_link, T_base;
  doPose(link, T_link);
  doPose(base, T_base);
  doPointJacobian(link, T_link.translation(), J);
  auto& Jb = J_scratch_b_;
  doPointJacobian(base, T_base.translation(), Jb);
  // d/dt(R_bᵀ (p_l − p_b)) = R_bᵀ (ṗ_l − ṗ_b + (p_l − p_b) × ω_b);  ω_rel = R_bᵀ (ω_l − ω_b)
  const Eigen::Matrix3d S = skew(T_link.translation() - T_base.translation());
  const Eigen::Matrix3d Rt = T_base.linear().transpose();
  Jb.topRows<3>() = J.topRows<3>() - Jb.topRows<3>();
  Jb.topRows<3>().noalias() += S * Jb.bottomRows<3>();
  Jb.bottomRows<3>() = J.bottomRows<3>() - Jb.bottomRows<3>();
  J.topRows<3>().noalias() = Rt * Jb.topRows<3>();
  J.bottomRows<3>().noalias() = Rt * Jb.bottomRows<3>();
}

void ModelInterface::getTwist(int link, Eigen::Ref<Vector6d> twist) const {
  getJacobian(link, J_scratch_a_);
  twist.noalias() = J_scratch_a_ * v_;
}

void ModelInterface::getRelativeTwist(int link, int base, Eigen::Ref<Vector6d> twist) const {
  getRelativeJacobian(link, base, J_scratch_a_);
  twist.noalias() = J_scratch_a_ * v_;
}

void ModelInterface::getJdotTimesV(int link, Eigen::Ref<Vector6d> jdot_v) const {
  checkLink(link, "getJdotTimesV");
  doJdotTimesV(link, jdot_v);
}

void ModelInterface::getCOM(Eigen::Ref<Eigen::Vector3d> com) const {
  checkUpdated("getCOM");
  doCOM(com);
}

void ModelInterface::getCOMJacobian(Eigen::Ref<Eigen::MatrixXd> J) const {
  checkUpdated("getCOMJacobian");
  checkMatrix(J, 3, nv_, "getCOMJacobian");
  doCOMJacobian(J);
}

void ModelInterface::getCOMVelocity(Eigen::Ref<Eigen::Vector3d> com_velocity) const {
  checkUpdated("getCOMVelocity");
  auto J = J_scratch_a_.topRows<3>();
  doCOMJacobian(J);
  com_velocity.noalias() = J * v_;
}

void ModelInterface::getCOMJdotTimesV(Eigen::Ref<Eigen::Vector3d> jdot_v) const {
  checkUpdated("getCOMJdotTimesV");
  doCOMJdotTimesV(jdot_v);
}

void ModelInterface::getInertiaMatrix(Eigen::Ref<Eigen::MatrixXd> M) const {
  checkUpdated("getInertiaMatrix");
  checkMatrix(M, nv_, nv_, "getInertiaMatrix");
  doInertiaMatrix(M);
}

void ModelInterface::getNonlinearTerms(Eigen::Ref<Eigen::VectorXd> h) const {
  checkUpdated("getNonlinearTerms");
  if (h.size() != nv_) throw std::invalid_argument(sizeMessage("getNonlinearTerms", h.size(), 1, nv_, 1));
  doNonlinearTerms(h);
}

void ModelInterface::getGravity(Eigen::Ref<Eigen::VectorXd> g) const {
  checkUpdated("getGravity");
  if (g.size() != nv_) throw std::invalid_argument(sizeMessage("getGravity", g.size(), 1, nv_, 1));
  // U = −m gᵀ c(q)  ⇒  ∂U/∂q = −m J_comᵀ g.
  auto J = J_scratch_a_.topRows<3>();
  doCOMJacobian(J);
  g.noalias() = J.transpose() * (-mass_ * gravity_);
}

void ModelInterface::getCentroidalMomentumMatrix(Eigen::Ref<Eigen::MatrixXd> A) const {
  checkUpdated("getCentroidalMomentumMatrix");
  checkMatrix(A, 6, nv_, "getCentroidalMomentumMatrix");
  doCentroidalMomentumMatrix(A);
}

void ModelInterface::getCentroidalMomentum(Eigen::Ref<Vector6d> h) const {
  checkUpdated("getCentroidalMomentum");
  doCentroidalMomentumMatrix(J_scratch_a_);
  h.noalias() = J_scratch_a_ * v_;
}

void ModelInterface::neutral(Eigen::Ref<Eigen::VectorXd> q) const {
  if (q.size() != nq_) throw std::invalid_argument(sizeMessage("neutral", q.size(), 1, nq_, 1));
  doNeutral(q);
}

void ModelInterface::integrate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
                               double dt, Eigen::Ref<Eigen::VectorXd> q_out) const {
  checkVector(q, nq_, "integrate (q)");
  checkVector(v, nv_, "integrate (v)");
  if (!std::isfinite(dt)) throw std::invalid_argument("integrate: dt is not finite");
  if (q_out.size() != nq_) throw std::invalid_argument(sizeMessage("integrate (q_out)", q_out.size(), 1, nq_, 1));
  doIntegrate(q, v, dt, q_out);
}

void ModelInterface::difference(const Eigen::Ref<const Eigen::VectorXd>& q1, const Eigen::Ref<const Eigen::VectorXd>& q0,
                                Eigen::Ref<Eigen::VectorXd> v_out) const {
  checkVector(q1, nq_, "difference (q1)");
  checkVector(q0, nq_, "difference (q0)");
  if (v_out.size() != nv_) throw std::invalid_argument(sizeMessage("difference (v_out)", v_out.size(), 1, nv_, 1));
  doDifference(q1, q0, v_out);
}

Eigen::Isometry3d ModelInterface::getPose(std::string_view link) const {
  Eigen::Isometry3d T;
  getPose(linkId(link), T);
  return T;
}

Eigen::Isometry3d ModelInterface::getPose(std::string_view link, std::string_view base) const {
  Eigen::Isometry3d T;
  getPose(linkId(link), linkId(base), T);
  return T;
}

Eigen::MatrixXd ModelInterface::getJacobian(std::string_view link) const {
  Eigen::MatrixXd J(6, nv_);
  getJacobian(linkId(link), J);
  return J;
}

Eigen::VectorXd qOf(const ModelInterface& model, const std::vector<std::pair<std::string, double>>& values,
                    const Eigen::Ref<const Eigen::VectorXd>& start) {
  if (start.size() != model.nq())
    throw std::invalid_argument("qOf: the start configuration has size " + std::to_string(start.size()) + ", nq = " +
                                std::to_string(model.nq()));
  Eigen::VectorXd q = start;
  for (const auto& [name, value] : values) q[findNameOrThrow(name, model.qNames(), "q coordinate")] = value;
  return q;
}

Eigen::VectorXd qOf(const ModelInterface& model, const std::vector<std::pair<std::string, double>>& values) {
  Eigen::VectorXd q0(model.nq());
  model.neutral(q0);
  return qOf(model, values, q0);
}

Eigen::VectorXd vOf(const ModelInterface& model, const std::vector<std::pair<std::string, double>>& values) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv());
  for (const auto& [name, value] : values) v[findNameOrThrow(name, model.vNames(), "v coordinate")] = value;
  return v;
}

double qAt(const ModelInterface& model, const Eigen::Ref<const Eigen::VectorXd>& q, std::string_view name) {
  if (q.size() != model.nq()) throw std::invalid_argument("qAt: q has size " + std::to_string(q.size()) + ", nq = " + std::to_string(model.nq()));
  return q[findNameOrThrow(name, model.qNames(), "q coordinate")];
}

double vAt(const ModelInterface& model, const Eigen::Ref<const Eigen::VectorXd>& v, std::string_view name) {
  if (v.size() != model.nv()) throw std::invalid_argument("vAt: v has size " + std::to_string(v.size()) + ", nv = " + std::to_string(model.nv()));
  return v[findNameOrThrow(name, model.vNames(), "v coordinate")];
}

void ModelInterface::addLoadWarning(const std::string& text) {
  load_warnings_.push_back(text);
  mot::warn(text);
}

void ModelInterface::adoptSrdf(Srdf srdf, const std::string& path) {
  for (const auto& w : srdf.warnings) addLoadWarning(w);
  srdf.warnings.clear();
  auto known = [&](const std::string& link) {
    return std::find(link_names_.begin(), link_names_.end(), link) != link_names_.end();
  };
  auto unknown = [&](const std::string& link, int line, const std::string& where) {
    addLoadWarning("SRDF '" + path + "'" + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + where +
                   ": " + unknownNameMessage(link, link_names_, "link") + " Skipped.");
  };
  std::vector<std::string> group_names;
  for (auto& g : srdf.groups) {
    group_names.push_back(g.name);
    std::vector<std::string> links;
    for (const auto& l : g.links)
      if (known(l)) links.push_back(l);
      else unknown(l, g.line, "group '" + g.name + "'");
    g.links = std::move(links);
    std::vector<SrdfChain> chains;
    for (const auto& c : g.chains) {
      const bool ok = known(c.base_link) && known(c.tip_link);
      if (ok) chains.push_back(c);
      else unknown(known(c.base_link) ? c.tip_link : c.base_link, g.line, "a chain of group '" + g.name + "'");
    }
    g.chains = std::move(chains);
  }
  std::vector<SrdfGroupState> states;
  for (auto& s : srdf.group_states)
    if (std::find(group_names.begin(), group_names.end(), s.group) != group_names.end()) states.push_back(std::move(s));
    else addLoadWarning("SRDF '" + path + "':" + std::to_string(s.line) + ": group_state '" + s.name +
                        "' names group '" + s.group + "', which the file lacks: skipped");
  srdf.group_states = std::move(states);
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto& [a, b] : srdf.disabled_collisions)
    if (known(a) && known(b)) pairs.emplace_back(a, b);
    else unknown(known(a) ? b : a, 0, "disable_collisions '" + a + "' / '" + b + "'");
  srdf.disabled_collisions = std::move(pairs);
  srdf_ = std::move(srdf);
}

}  // namespace mot::model
