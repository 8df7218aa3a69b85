// Collision meshes (mot/collision/mesh.h): STL (binary and ASCII), OBJ and COLLADA files read into the same
// cube; a mesh collides as its convex hull, so a cube mesh measures like the Box primitive (against the
// closed form, to GJK's tolerance) and a non-convex star prism like its hull (the case FCL's edge walking
// would get wrong); planes take the lowest vertex exactly; a URDF's meshes are loaded where their files
// exist and skipped (counted) where they do not; bad files are named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "common/test_utils.h"
#include "mot/collision/distance.h"
#include "mot/collision/mesh.h"
#include "mot/collision/robot_geometry.h"

namespace {

using mot::testing::randomPose;

using mot::collision::Collider;
using mot::collision::Shape;
namespace fs = std::filesystem;

std::string dir() {
  const std::string d = ::testing::TempDir() + "mot_meshes";
  fs::create_directories(d);
  return d;
}

// The 8 corners and 12 triangles of a cube of edge `a` centred at the origin.
void cube(double a, std::vector<Eigen::Vector3d>& v, std::vector<Eigen::Vector3i>& t) {
  v.clear();
  for (int i = 0; i < 8; ++i) v.emplace_back((i & 1 ? 0.5 : -0.5) * a, (i & 2 ? 0.5 : -0.5) * a, (i & 4 ? 0.5 : -0.5) * a);
  t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
}

std::string writeBinaryStl(const std::string& name, double a) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  cube(a, v, t);
  const std::string path = dir() + "/" + name;
  std::ofstream out(path, std::ios::binary);
  char header[80] = "solid but binary";  // a binary STL may start with "solid": its size decides
  out.write(header, 80);
  const std::uint32_t n = static_cast<std::uint32_t>(t.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& tri : t) {
    float f[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) f[3 + 3 * k + c] = static_cast<float>(v[static_cast<std::size_t>(tri[k])][c]);
    out.write(reinterpret_cast<const char*>(f), 48);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
  return path;
}

std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = dir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string asciiStl(double a) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  cube(a, v, t);
  std::ostringstream o;
  o << "solid cube\n";
  for (const auto& tri : t) {
    o << " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto& p = v[static_cast<std::size_t>(tri[k])];
      o << "   vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << "\n";
    }
    o << "  endloop\n endfacet\n";
  }
  o << "endsolid cube\n";
  return o.str();
}

std::string objCube(double a) {  // quads, shared vertices
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  cube(a, v, t);
  std::ostringstream o;
  o << "# a cube\n";
  for (const auto& p : v) o << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << "\n";
  o << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return o.str();
}

std::string daeCube(double a) {  // centimetres: <unit meter="0.01">
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  cube(100 * a, v, t);
  std::ostringstream o;
  o << R"(<?xml version="1.0"?><COLLADA><asset><unit meter="0.01"/></asset><library_geometries><geometry id="g"><mesh>
<source id="pos"><float_array id="pa" count="24">)";
  for (const auto& p : v) o << p.x() << ' ' << p.y() << ' ' << p.z() << ' ';
  o << R"(</float_array></source><vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
<triangles count="12"><input semantic="VERTEX" source="#verts" offset="0"/><p>)";
  for (const auto& tri : t) o << tri[0] << ' ' << tri[1] << ' ' << tri[2] << ' ';
  o << "</p></triangles></mesh></geometry></library_geometries></COLLADA>\n";
  return o.str();
}

}  // namespace

TEST(Meshes, EveryFormatReadsTheSameCube) {
  const std::vector<std::string> paths = {writeBinaryStl("cube.stl", 0.2), writeText("cube_ascii.STL", asciiStl(0.2)),
                                          writeText("cube.obj", objCube(0.2)), writeText("cube.dae", daeCube(0.2))};
  for (const auto& path : paths) {
    const auto mesh = mot::collision::readMesh(path, Eigen::Vector3d(1, 2, 1));
    EXPECT_EQ(mesh->triangles.size(), 12u) << path;
    const Shape s = Shape::convexMesh(mesh);
    EXPECT_LT((s.size - Eigen::Vector3d(0.2, 0.4, 0.2)).norm(), 1e-6) << path;  // the scale applied
  }
  // A negative scale mirrors (COMAN's right-leg meshes): accepted, the extents positive.
  const auto mirrored = mot::collision::readMesh(paths[2], Eigen::Vector3d(1, -1, 1));
  EXPECT_LT((Shape::convexMesh(mirrored).size - Eigen::Vector3d::Constant(0.2)).norm(), 1e-9);
}

TEST(Meshes, ACubeMeshMeasuresLikeTheBox) {
  const auto mesh = mot::collision::readMesh(writeText("cube2.obj", objCube(0.2)));
  Collider c({Shape::convexMesh(mesh), Shape::box(Eigen::Vector3d::Constant(0.2)), Shape::sphere(0.05),
              Shape::capsule(0.03, 0.2), Shape::plane()});
  std::mt19937 rng(4);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Isometry3d Tm = randomPose(rng, 0.1), To = randomPose(rng, 0.5);
    for (int other : {2, 3}) {
      const auto mesh_d = c.distance(0, Tm, other, To), box_d = c.distance(1, Tm, other, To);  // box: closed form
      if (box_d.distance < 0.01) continue;  // apart (EPA's penetration depths are looser)
      EXPECT_NEAR(mesh_d.distance, box_d.distance, 3e-4) << "trial " << trial;
      EXPECT_LT((mesh_d.point_b - box_d.point_b).norm(), 2e-2) << "trial " << trial;
    }
    // The plane: the lowest corner, exactly.
    const auto plane_mesh = c.distance(4, Eigen::Isometry3d::Identity(), 0, Tm);
    const auto plane_box = c.distance(4, Eigen::Isometry3d::Identity(), 1, Tm);
    EXPECT_NEAR(plane_mesh.distance, plane_box.distance, 1e-12);
  }
  EXPECT_FALSE(c.analytic(0, 2));  // FCL
}

TEST(Meshes, ANonConvexMeshCollidesAsItsHull) {
  // A 10-pointed star prism, watertight, 40 vertices (> 32: FCL 0.7 would walk its edges): outer radius 0.1,
  // inner 0.04, height 0.1. A sphere towards a notch is kept at the hull, the chord between two points.
  const int points = 10;
  std::ostringstream o;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < 2 * points; ++k) {
      const double r = k % 2 ? 0.04 : 0.1, angle = M_PI * k / points;
      o << "v " << r * std::cos(angle) << ' ' << r * std::sin(angle) << ' ' << (z ? 0.05 : -0.05) << "\n";
    }
  const int n = 2 * points;
  for (int k = 0; k < n; ++k) {
    const int a = k + 1, b = (k + 1) % n + 1;
    o << "f " << a << ' ' << b << ' ' << b + n << ' ' << a + n << "\n";  // the side
  }
  o << "f";
  for (int k = n; k >= 1; --k) o << ' ' << k;  // the caps (star polygons: fan-triangulated, still watertight)
  o << "\nf";
  for (int k = 1; k <= n; ++k) o << ' ' << k + n;
  o << "\n";
  const auto mesh = mot::collision::readMesh(writeText("star.obj", o.str()));
  EXPECT_EQ(mesh->vertices.size(), 40u);
  Collider c({Shape::convexMesh(mesh), Shape::sphere(0.01)});
  for (int k = 1; k < 2 * points; k += 2) {  // towards each notch
    const double angle = M_PI * k / points;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = 0.3 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
    const double hull = 0.1 * std::cos(M_PI / points);  // the chord's distance from the axis
    EXPECT_NEAR(c.distance(0, Eigen::Isometry3d::Identity(), 1, T).distance, 0.3 - hull - 0.01, 3e-4) << "notch " << k;
  }
}

TEST(Meshes, UrdfMeshesLoadWhereTheirFilesExist) {
  const std::string root = dir() + "/pkg_root";
  fs::create_directories(root + "/arm_description/meshes");
  fs::create_directories(root + "/arm_description/urdf");
  writeBinaryStl("../mot_meshes/pkg_root/arm_description/meshes/link1.stl", 0.1);
  std::ofstream(root + "/arm_description/urdf/link2.obj") << objCube(0.05);
  const std::string urdf = root + "/arm_description/urdf/arm.urdf";
  std::ofstream(urdf) << R"(<robot name="arm">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="link1"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.1"/><geometry><mesh filename="package://arm_description/meshes/link1.stl" scale="2 2 2"/></geometry></collision></link>
  <link name="link2"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="link2.obj"/></geometry></collision>
    <collision><geometry><mesh filename="package://arm_description/meshes/absent.stl"/></geometry></collision></link>
  <link name="link3"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="package://arm_description/meshes/gone.dae"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>)";
  auto model = mot::model::loadModel(urdf);
  mot::collision::RobotGeometry g(*model, urdf);
  EXPECT_EQ(g.meshesLoaded(), 2);
  EXPECT_EQ(g.meshesSkipped(), 2);
  const auto& l1 = g.link("link1");
  ASSERT_EQ(l1.shapes.size(), 1u);
  EXPECT_EQ(l1.shapes[0].type, Shape::Type::Mesh);
  EXPECT_LT((l1.shapes[0].size - Eigen::Vector3d::Constant(0.2)).norm(), 1e-6);  // 0.1 m cube, scale 2
  EXPECT_NEAR(l1.shapes[0].pose.translation().z(), 0.1, 1e-12);
  EXPECT_FALSE(l1.fitted);
  EXPECT_EQ(g.link("link2").shapes.size(), 1u);  // the absent one skipped
  EXPECT_TRUE(g.link("link3").fitted || g.link("link3").shapes.empty());  // no file: fitted (a ball of its mass)
}

TEST(Meshes, BadFilesAreNamed) {
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(writeText("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n")); }, "line 3");
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(writeText("bad.ply", "ply\n")); }, "unknown mesh format '.ply'");
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(writeText("empty.obj", "v 0 0 0\n")); }, "no triangles");
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(writeText("bad.dae", "<COLLADA><library_geometries>")); }, "bad.dae");
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(dir() + "/none.stl"); }, "cannot be read");
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(writeText("c.obj", objCube(1)), Eigen::Vector3d(1, 0, 1)); }, "non-zero");
}
