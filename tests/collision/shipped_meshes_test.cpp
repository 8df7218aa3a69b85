// The shared models' meshes as assimp reads them (mot/collision/mesh.h): in every URDF of ../shared/models,
// each link's collision meshes, placed by their <origin> and scaled, lie within the extent of the same link's
// visual meshes (both in the link frame, the visual box widened by 5 mm: some collision hulls are padded, by
// 2.05 mm at most). A collision mesh read in the wrong units, without its node transforms or on the wrong up
// axis comes out metres wide or turned away from its visual twin (the failure this guards: a 27 × 34 × 53 m
// torso hull).
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <sstream>

#include "common/test_utils.h"
#include "mot/collision/mesh.h"
#include "mot/collision/robot_geometry.h"

namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d originOf(const tinyxml2::XMLElement* e) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const auto* o = e->FirstChildElement("origin");
  if (!o) return T;
  auto triple = [&](const char* key) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    if (const char* text = o->Attribute(key)) std::istringstream(text) >> v.x() >> v.y() >> v.z();
    return v;
  };
  const Eigen::Vector3d rpy = triple("rpy");
  T.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = triple("xyz");
  return T;
}

// The link-frame vertices of a link's <visual> or <collision> meshes whose files exist.
std::vector<Eigen::Vector3d> meshPoints(const tinyxml2::XMLElement* link, const char* kind, const std::string& urdf) {
  std::vector<Eigen::Vector3d> out;
  for (const auto* e = link->FirstChildElement(kind); e; e = e->NextSiblingElement(kind)) {
    const auto* g = e->FirstChildElement("geometry");
    const auto* m = g ? g->FirstChildElement("mesh") : nullptr;
    if (!m || !m->Attribute("filename")) continue;
    const std::string file = mot::collision::resolveMeshPath(m->Attribute("filename"), urdf);
    if (file.empty()) continue;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    if (const char* s = m->Attribute("scale")) std::istringstream(s) >> scale.x() >> scale.y() >> scale.z();
    const Eigen::Isometry3d T = originOf(e);
    const auto mesh = mot::collision::readMesh(file, scale);
    for (const auto& v : mesh->vertices) out.push_back(T * v);
  }
  return out;
}

TEST(ShippedMeshes, CollisionHullsLieWithinTheirVisualExtent) {
  int urdfs = 0, compared = 0, read = 0;
  for (const auto& entry : fs::recursive_directory_iterator(mot::testing::modelPath(""))) {
    if (entry.path().extension() != ".urdf") continue;
    const std::string urdf = entry.path().string();
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(urdf.c_str()), tinyxml2::XML_SUCCESS) << urdf;
    ++urdfs;
    for (const auto* link = doc.RootElement()->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
      const auto collision = meshPoints(link, "collision", urdf);
      read += !collision.empty();
      for (const auto& p : collision) ASSERT_LT(p.norm(), 2.0) << urdf << " link " << link->Attribute("name");
      const auto visual = meshPoints(link, "visual", urdf);
      if (collision.empty() || visual.empty()) continue;
      Eigen::Vector3d lo = visual.front(), hi = lo;
      for (const auto& v : visual) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      const Eigen::Vector3d margin = Eigen::Vector3d::Constant(0.005);  // padded hulls: 2.05 mm at most, measured
      ++compared;
      double worst = 0;
      for (const auto& p : collision)
        worst = std::max(worst, ((lo - margin - p).cwiseMax(p - hi - margin)).maxCoeff());
      EXPECT_LE(worst, 0.0) << urdf << " link " << link->Attribute("name") << ": a collision vertex lies " << worst
                            << " m outside the visual extent";
    }
  }
  std::printf("%d URDFs: %d links with collision meshes read, %d compared with their visual meshes\n", urdfs, read, compared);
  EXPECT_GT(compared, 20);
}

}  // namespace

namespace {

TEST(ShippedMeshes, AnMjcfRobotsGeometryIsItsCollidingGeoms) {
  // Menagerie's G1: each body's colliding geoms (the visual meshes left out), its collision meshes as MuJoCo
  // compiled them; SelfCollision pairs skip parent and child.
  const std::string path = mot::testing::modelPath("menagerie/unitree_g1/g1.xml");
  auto g1 = mot::model::loadModel(path);
  g1->update();
  mot::collision::RobotGeometry g(*g1, path);
  EXPECT_GT(g.meshesLoaded(), 10);
  ASSERT_EQ(g.link("left_ankle_roll_link").shapes.size(), 4u);  // the foot's four spheres
  for (const auto& s : g.link("left_ankle_roll_link").shapes) {
    EXPECT_EQ(s.type, mot::collision::Shape::Type::Sphere);
    EXPECT_NEAR(s.size.x(), 0.001, 1e-12);
    EXPECT_NEAR(s.pose.translation().z(), -0.03, 1e-12);
  }
  const auto& pelvis = g.link("pelvis").shapes;
  ASSERT_EQ(pelvis.size(), 1u);  // its collision mesh (the visual ones have contype = conaffinity = 0)
  EXPECT_EQ(pelvis[0].type, mot::collision::Shape::Type::Mesh);
  EXPECT_LT(pelvis[0].size.maxCoeff(), 0.5);
  const auto pairs = g.selfCollisionPairs({});
  EXPECT_GT(pairs.size(), 100u);
  for (const auto& [a, b] : pairs) {
    const auto &la = g.links()[static_cast<std::size_t>(a)], &lb = g.links()[static_cast<std::size_t>(b)];
    EXPECT_FALSE(la.link == "left_ankle_pitch_link" && lb.link == "left_ankle_roll_link") << "parent and child";
  }
}

}  // namespace
