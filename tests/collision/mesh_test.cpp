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

// A COLLADA file: a cube of edge `edge` (in the file's units, `meter` metres each) under `nodes` (the node
// elements that wrap <instance_geometry>, outermost first), declaring `up_axis`.
std::string dae(double edge, double meter, const std::string& up_axis, const std::vector<std::string>& nodes) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  cube(edge, v, t);
  std::ostringstream o;
  o << R"(<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit meter=")" << meter << R"("/><up_axis>)" << up_axis << R"(</up_axis></asset><library_geometries><geometry id="g"><mesh>
<source id="pos"><float_array id="pa" count="24">)";
  for (const auto& p : v) o << p.x() << ' ' << p.y() << ' ' << p.z() << ' ';
  o << R"(</float_array><technique_common><accessor source="#pa" count="8" stride="3"><param name="X" type="float"/>
<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
<triangles count="12"><input semantic="VERTEX" source="#verts" offset="0"/><p>)";
  for (const auto& tri : t) o << tri[0] << ' ' << tri[1] << ' ' << tri[2] << ' ';
  o << "</p></triangles></mesh></geometry></library_geometries>\n<library_visual_scenes><visual_scene id=\"s\">";
  for (std::size_t k = 0; k < nodes.size(); ++k) o << "<node id=\"n" << k << "\">" << nodes[k];
  o << "<instance_geometry url=\"#g\"/>";
  for (std::size_t k = 0; k < nodes.size(); ++k) o << "</node>";
  o << "</visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>\n";
  return o.str();
}

std::string daeCube(double a) { return dae(100 * a, 0.01, "Z_UP", {""}); }  // centimetres: <unit meter="0.01">

// The axis-aligned extents and the centre of a mesh's vertices.
std::pair<Eigen::Vector3d, Eigen::Vector3d> extent(const mot::collision::TriangleMesh& m) {
  Eigen::Vector3d lo = m.vertices.front(), hi = lo;
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {hi - lo, 0.5 * (hi + lo)};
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
  EXPECT_LT((Shape::convexMesh(mirrored).size - Eigen::Vector3d::Constant(0.2)).norm(), 1e-7);  // single precision (assimp)
}

TEST(Meshes, ADaeWithScaledAndRotatedNodesMeasuresLikeItsStlTwin) {
  // The twin: a 0.1 × 0.2 × 0.3 m box centred at (0.01, 0.02, 0.03) m, as a binary STL (a scaled cube).
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  cube(1.0, v, t);
  const std::string stl = dir() + "/twin.stl";
  {
    std::ofstream out(stl, std::ios::binary);
    char header[80] = "twin";
    out.write(header, 80);
    const std::uint32_t n = static_cast<std::uint32_t>(t.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& tri : t) {
      float f[12] = {0, 0, 0};
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d p = v[static_cast<std::size_t>(tri[k])].cwiseProduct(Eigen::Vector3d(0.1, 0.2, 0.3)) +
                                  Eigen::Vector3d(0.01, 0.02, 0.03);
        for (int c = 0; c < 3; ++c) f[3 + 3 * k + c] = static_cast<float>(p[c]);
      }
      out.write(reinterpret_cast<const char*>(f), 48);
      const std::uint16_t attr = 0;
      out.write(reinterpret_cast<const char*>(&attr), 2);
    }
  }
  // The same box in centimetres, from a unit cube: a parent node moves it 1 cm along x; its child moves it
  // (0, 2, 3) cm, turns it 90° about z and scales it (20, 10, 30), applied right to left as COLLADA does.
  const std::vector<std::string> nodes = {"<translate>1 0 0</translate>",
                                          "<translate>0 2 3</translate><rotate>0 0 1 90</rotate><scale>20 10 30</scale>"};
  const auto twin = mot::collision::readMesh(stl);
  const auto z_up = mot::collision::readMesh(writeText("twin_z.dae", dae(1.0, 0.01, "Z_UP", nodes)));
  const auto [twin_size, twin_centre] = extent(*twin);
  const auto [size, centre] = extent(*z_up);
  EXPECT_LT((twin_size - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-7);
  EXPECT_LT((size - twin_size).norm(), 1e-7) << size.transpose();
  EXPECT_LT((centre - twin_centre).norm(), 1e-7) << centre.transpose();
  EXPECT_EQ(z_up->triangles.size(), twin->triangles.size());
  // Every vertex of one is a vertex of the other.
  for (const auto& p : z_up->vertices) {
    double nearest = 1e9;
    for (const auto& q : twin->vertices) nearest = std::min(nearest, (p - q).norm());
    EXPECT_LT(nearest, 1e-7);
  }
  // Y_UP: the file's y axis is up, so it becomes z (URDF is z-up): (x, y, z) → (x, −z, y).
  const auto y_up = mot::collision::readMesh(writeText("twin_y.dae", dae(1.0, 0.01, "Y_UP", nodes)));
  const auto [y_size, y_centre] = extent(*y_up);
  EXPECT_LT((y_size - Eigen::Vector3d(0.1, 0.3, 0.2)).norm(), 1e-7) << y_size.transpose();
  EXPECT_LT((y_centre - Eigen::Vector3d(0.01, -0.03, 0.02)).norm(), 1e-7) << y_centre.transpose();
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
    EXPECT_NEAR(plane_mesh.distance, plane_box.distance, 1e-8);  // the vertices in single precision (assimp)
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
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(writeText("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n")); }, "bad.obj");
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(writeText("bad.xyz", "ply\n")); }, "unknown mesh format '.xyz'");
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(writeText("empty.obj", "v 0 0 0\n")); }, "empty.obj");
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(writeText("bad.dae", "<COLLADA><library_geometries>")); }, "bad.dae");
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(dir() + "/none.stl"); }, "cannot be read");
  mot::testing::expectInvalidArgument([] { mot::collision::readMesh(writeText("c.obj", objCube(1)), Eigen::Vector3d(1, 0, 1)); }, "non-zero");
}
