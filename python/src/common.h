#pragma once
// Shared by the binding files of the `mot` Python module (one file per area, mirroring include/mot/).
//
// Ownership: the C++ tasks, constraints and Contacts share the ownership of the model (and the Contacts) they
// reference (mot/common/shared_ref.h); the Python objects hold the C++ ones by the same std::shared_ptr,
// so a model dropped in Python lives as long as a task built on it, wherever that task ends up.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mot/common/blocks.h"
#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"

namespace mot::python {

namespace py = pybind11;
using ModelPtr = std::shared_ptr<model::ModelInterface>;
using ContactsPtr = std::shared_ptr<force::Contacts>;

inline void checkNotNull(const void* p, const char* what) {
  if (!p) throw std::invalid_argument(std::string(what) + " is None");
}

/// Poses cross the boundary as 4 x 4 homogeneous matrices (numpy has no Isometry3d).
inline Eigen::Matrix4d toMatrix(const Eigen::Isometry3d& T) { return T.matrix(); }
inline Eigen::Isometry3d toIsometry(const Eigen::Matrix4d& M, const char* what) {
  if (!M.allFinite()) throw std::invalid_argument(std::string(what) + ": the pose has NaN or Inf entries");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if (!M.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-12) ||
      !(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || R.determinant() < 0)
    throw std::invalid_argument(std::string(what) +
                                ": expected a 4 x 4 homogeneous transform (rotation block orthonormal, last row 0 0 0 1)");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

void bindModel(py::module_& m);
void bindForce(py::module_& m);
void bindSim(py::module_& m);
void bindTasks(py::module_& m);
void bindConstraints(py::module_& m);
void bindCollision(py::module_& m);  // after bindConstraints: its constraints join mot.constraints.velocity
void bindStack(py::module_& m);
void bindSolvers(py::module_& m);
void bindReference(py::module_& m);
void bindIo(py::module_& m);
void bindDynamics(py::module_& m);  // after bindStack: mot.stack.Layout, mot.tasks.acceleration, ...

/// Blocks cross the boundary as a list of (name, size) pairs.
inline std::vector<std::pair<std::string, int>> blocksToPython(const Blocks& blocks) {
  std::vector<std::pair<std::string, int>> out;
  for (const auto& b : blocks) out.emplace_back(b.name, b.size);
  return out;
}

}  // namespace mot::python
