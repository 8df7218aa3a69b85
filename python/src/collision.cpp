// mot.collision (Shape, RobotGeometry) and the collision constraints in mot.constraints.velocity
// (SelfCollision, CollisionAvoidance). Poses are 4 x 4 matrices; the geometry reads the model's own URDF.
#include "common.h"
#include "mot/collision/robot_geometry.h"
#include "mot/constraints/velocity/collision_avoidance.h"
#include "mot/constraints/velocity/self_collision.h"

namespace mot::python {

namespace {

using collision::Shape;
namespace vc = constraints::velocity;

vc::DamperOptions options(double d_s, double d_i, double xi, int max_rows) { return {d_s, d_i, xi, max_rows}; }

}  // namespace

void bindCollision(py::module_& root) {
  py::module_ m = root.def_submodule("collision", "Collision shapes and a robot's geometry (mot::collision).");
  py::class_<Shape>(m, "Shape", "A collision primitive (mot/collision/shape.h), its pose a 4 x 4 matrix.")
      .def_static("sphere", [](double r, const Eigen::Matrix4d& pose) { return Shape::sphere(r, toIsometry(pose, "Shape.sphere")); },
                  py::arg("radius"), py::arg("pose") = Eigen::Matrix4d::Identity())
      .def_static(
          "capsule", [](double r, double l, const Eigen::Matrix4d& pose) { return Shape::capsule(r, l, toIsometry(pose, "Shape.capsule")); },
          py::arg("radius"), py::arg("length"), py::arg("pose") = Eigen::Matrix4d::Identity())
      .def_static(
          "box", [](const Eigen::Vector3d& size, const Eigen::Matrix4d& pose) { return Shape::box(size, toIsometry(pose, "Shape.box")); },
          py::arg("size"), py::arg("pose") = Eigen::Matrix4d::Identity())
      .def_static("plane", [](const Eigen::Matrix4d& pose) { return Shape::plane(toIsometry(pose, "Shape.plane")); },
                  py::arg("pose") = Eigen::Matrix4d::Identity())
      .def_static(
          "mesh",
          [](const std::string& path, const Eigen::Vector3d& scale, const Eigen::Matrix4d& pose) {
            return Shape::convexMesh(collision::readMesh(path, scale), toIsometry(pose, "Shape.mesh"));
          },
          py::arg("path"), py::arg("scale") = Eigen::Vector3d::Ones(), py::arg("pose") = Eigen::Matrix4d::Identity(),
          "A mesh file (any format assimp reads: .stl, .obj, .dae, ...), colliding as its convex hull (mot/collision/mesh.h).")
      .def_property_readonly("vertices", [](const Shape& s) {
        Eigen::MatrixXd V(s.mesh ? static_cast<Eigen::Index>(s.mesh->vertices.size()) : 0, 3);
        for (Eigen::Index i = 0; i < V.rows(); ++i) V.row(i) = s.mesh->vertices[static_cast<std::size_t>(i)].transpose();
        return V;
      }, "A mesh's vertices (n x 3, its frame); empty for the primitives.")
      .def_property_readonly("type", [](const Shape& s) { return std::string(collision::toString(s.type)); })
      .def_readwrite("size", &Shape::size)
      .def_property_readonly("pose", [](const Shape& s) { return toMatrix(s.pose); })
      .def_readwrite("name", &Shape::name);

  py::class_<collision::RobotGeometry, std::shared_ptr<collision::RobotGeometry>>(
      m, "RobotGeometry", "Each link's shapes: URDF primitives, capsules fitted elsewhere (mot/collision/robot_geometry.h).")
      .def(py::init([](const ModelPtr& model, const std::string& urdf, const std::map<std::string, double>& radius) {
             checkNotNull(model.get(), "RobotGeometry: model");
             collision::FitOptions fit;
             fit.radius = radius;
             return std::make_shared<collision::RobotGeometry>(*model, urdf, fit);
           }),
           py::arg("model"), py::arg("urdf"), py::arg("radius") = std::map<std::string, double>{})
      .def("meshesLoaded", &collision::RobotGeometry::meshesLoaded)
      .def("meshesSkipped", &collision::RobotGeometry::meshesSkipped)
      .def("links", [](const collision::RobotGeometry& g) {
        py::dict out;
        for (const auto& l : g.links()) out[py::str(l.link)] = py::cast(l.shapes);
        return out;
      }, "{link: [Shape, ...]}, in the link's frame.")
      .def("selfCollisionPairs", [](const collision::RobotGeometry& g, const ModelPtr& model) {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& [a, b] : g.selfCollisionPairs(model->srdf()))
          out.emplace_back(g.links()[static_cast<std::size_t>(a)].link, g.links()[static_cast<std::size_t>(b)].link);
        return out;
      }, py::arg("model"), "The link pairs that may collide (adjacent bodies and the SRDF's disable_collisions removed).");

  py::module_ velocity = root.attr("constraints").attr("velocity").cast<py::module_>();
  py::class_<vc::CollisionDamper, constraints::Constraint, vc::CollisionDamper::Ptr>(velocity, "CollisionDamper")
      .def("minimumDistance", &vc::CollisionDamper::minimumDistance)
      .def("closestPair", [](const vc::CollisionDamper& d) { return d.closestPair() < 0 ? std::string() : d.pairName(d.closestPair()); })
      .def("withinInfluence", &vc::CollisionDamper::withinInfluence)
      .def("penetrating", &vc::CollisionDamper::penetrating)
      .def("pairs", &vc::CollisionDamper::pairs)
      .def("yielded", &vc::CollisionDamper::yielded)
      .def("setWithin", &vc::CollisionDamper::setWithin, py::arg("within"));
  py::class_<vc::SelfCollision, vc::CollisionDamper, vc::SelfCollision::Ptr>(velocity, "SelfCollision")
      .def(py::init([](const ModelPtr& model, const std::shared_ptr<collision::RobotGeometry>& geometry, double d_s, double d_i, double xi,
                       int max_rows, const std::vector<std::pair<std::string, std::string>>& pairs, std::string name,
                       const std::vector<std::pair<std::string, std::string>>& keep, bool keep_all) {
             checkNotNull(model.get(), "SelfCollision: model");
             checkNotNull(geometry.get(), "SelfCollision: geometry");
             using Pairs = std::vector<std::pair<int, int>>;
             return std::make_shared<vc::SelfCollision>(
                 model, *geometry, options(d_s, d_i, xi, max_rows), pairs.empty() ? Pairs{} : geometry->pairsOf(pairs),
                 keep.empty() ? Pairs{} : geometry->pairsOf(keep), keep_all, std::move(name));
           }),
           py::arg("model"), py::arg("geometry"), py::arg("d_s") = 0.02, py::arg("d_i") = 0.10, py::arg("xi") = 0.2,
           py::arg("max_rows") = 32, py::arg("pairs") = std::vector<std::pair<std::string, std::string>>{},
           py::arg("name") = "self_collision", py::arg("keep") = std::vector<std::pair<std::string, std::string>>{},
           py::arg("keep_all") = false,
           "Velocity dampers between the robot's own links (mot/constraints/velocity/self_collision.h). Pairs closer "
           "than d_s at construction are dropped (droppedPairs(), with their distance) unless named in `keep` or "
           "keep_all.")
      .def("droppedPairs",
           [](const vc::SelfCollision& k) {
             std::vector<std::pair<std::string, double>> out;
             for (const auto& d : k.droppedPairs()) out.emplace_back(d.links, d.distance);
             return out;
           },
           "[(\"LinkA/LinkB\", distance in m at construction), ...]: the pairs left out")
      .def("candidatePairs", &vc::SelfCollision::candidatePairs)
      .def("linkPairs", &vc::SelfCollision::linkPairs);
  py::class_<vc::CollisionAvoidance, vc::CollisionDamper, vc::CollisionAvoidance::Ptr>(velocity, "CollisionAvoidance")
      .def(py::init([](const ModelPtr& model, const std::shared_ptr<collision::RobotGeometry>& geometry,
                       std::vector<Shape> obstacles, double d_s, double d_i, double xi, int max_rows,
                       const std::vector<std::string>& links, std::string name) {
             checkNotNull(model.get(), "CollisionAvoidance: model");
             checkNotNull(geometry.get(), "CollisionAvoidance: geometry");
             return std::make_shared<vc::CollisionAvoidance>(model, *geometry, std::move(obstacles),
                                                             options(d_s, d_i, xi, max_rows), links, std::move(name));
           }),
           py::arg("model"), py::arg("geometry"), py::arg("obstacles"), py::arg("d_s") = 0.02, py::arg("d_i") = 0.10,
           py::arg("xi") = 0.2, py::arg("max_rows") = 32, py::arg("links") = std::vector<std::string>{},
           py::arg("name") = "collision_avoidance");
}

}  // namespace mot::python
