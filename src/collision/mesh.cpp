#include "mot/collision/mesh.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mot::collision {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::invalid_argument("mesh '" + path + "': " + why);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void readStl(const std::string& path, const std::string& bytes, TriangleMesh& mesh) {
  // Binary: an 80-byte header, a triangle count, 50 bytes per triangle. ASCII files start with "solid" but
  // so do some binary ones: the size decides.
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50 * static_cast<std::size_t>(n)) {
      for (std::uint32_t t = 0; t < n; ++t) {
        const char* p = bytes.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;  // after the normal
        Eigen::Vector3i tri;
        for (int k = 0; k < 3; ++k) {
          float v[3];
          std::memcpy(v, p + 12 * k, 12);
          mesh.vertices.emplace_back(v[0], v[1], v[2]);
          tri[k] = static_cast<int>(mesh.vertices.size()) - 1;
        }
        mesh.triangles.push_back(tri);
      }
      return;
    }
  }
  if (lower(bytes.substr(0, 5)) != "solid") fail(path, "neither a binary STL (its size does not match its triangle count) nor an ASCII one");
  std::istringstream in(bytes);
  std::string word;
  std::vector<int> corner;
  while (in >> word) {
    if (lower(word) != "vertex") continue;
    Eigen::Vector3d v;
    if (!(in >> v.x() >> v.y() >> v.z())) fail(path, "a vertex without three numbers");
    mesh.vertices.push_back(v);
    corner.push_back(static_cast<int>(mesh.vertices.size()) - 1);
    if (corner.size() == 3) {
      mesh.triangles.emplace_back(corner[0], corner[1], corner[2]);
      corner.clear();
    }
  }
}

void readObj(const std::string& path, const std::string& text, TriangleMesh& mesh) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream l(line);
    std::string tag;
    if (!(l >> tag)) continue;
    if (tag == "v") {
      Eigen::Vector3d v;
      if (!(l >> v.x() >> v.y() >> v.z())) fail(path, "line " + std::to_string(number) + ": a vertex needs three numbers");
      mesh.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<int> face;
      std::string item;
      while (l >> item) {
        int i = 0;
        try {
          i = std::stoi(item.substr(0, item.find('/')));
        } catch (const std::exception&) {
          fail(path, "line " + std::to_string(number) + ": '" + item + "' is not a vertex index");
        }
        i = i < 0 ? static_cast<int>(mesh.vertices.size()) + i : i - 1;  // 1-based, negative from the end
        if (i < 0 || i >= static_cast<int>(mesh.vertices.size()))
          fail(path, "line " + std::to_string(number) + ": vertex index " + item + " out of range");
        face.push_back(i);
      }
      if (face.size() < 3) fail(path, "line " + std::to_string(number) + ": a face needs three vertices");
      for (std::size_t k = 1; k + 1 < face.size(); ++k) mesh.triangles.emplace_back(face[0], face[k], face[k + 1]);
    }
  }
}

std::vector<double> numbersOf(const char* text) {
  std::vector<double> out;
  std::istringstream in(text ? text : "");
  double x;
  while (in >> x) out.push_back(x);
  return out;
}

void readDae(const std::string& path, const std::string& text, TriangleMesh& mesh) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    fail(path, "line " + std::to_string(doc.ErrorLineNum()) + ": " + doc.ErrorStr());
  const auto* root = doc.FirstChildElement("COLLADA");
  if (!root) fail(path, "no <COLLADA> element");
  double unit = 1.0;
  if (const auto* asset = root->FirstChildElement("asset"))
    if (const auto* u = asset->FirstChildElement("unit")) unit = u->DoubleAttribute("meter", 1.0);
  const auto* library = root->FirstChildElement("library_geometries");
  if (!library) fail(path, "no <library_geometries>");
  for (const auto* g = library->FirstChildElement("geometry"); g; g = g->NextSiblingElement("geometry")) {
    const auto* m = g->FirstChildElement("mesh");
    if (!m) continue;
    // The positions: <vertices><input semantic="POSITION" source="#id"/></vertices> → <source id><float_array>.
    std::string vertices_id, position_id;
    if (const auto* v = m->FirstChildElement("vertices")) {
      vertices_id = v->Attribute("id") ? v->Attribute("id") : "";
      for (const auto* in = v->FirstChildElement("input"); in; in = in->NextSiblingElement("input"))
        if (in->Attribute("semantic", "POSITION") && in->Attribute("source")) position_id = in->Attribute("source") + 1;
    }
    std::vector<double> xyz;
    for (const auto* s = m->FirstChildElement("source"); s; s = s->NextSiblingElement("source"))
      if (s->Attribute("id") && position_id == s->Attribute("id"))
        if (const auto* a = s->FirstChildElement("float_array")) xyz = numbersOf(a->GetText());
    if (xyz.empty() || xyz.size() % 3) fail(path, "geometry without a POSITION source of x y z triples");
    const int base = static_cast<int>(mesh.vertices.size()), count = static_cast<int>(xyz.size() / 3);
    for (int i = 0; i < count; ++i) mesh.vertices.emplace_back(unit * xyz[3 * i], unit * xyz[3 * i + 1], unit * xyz[3 * i + 2]);
    for (const char* kind : {"triangles", "polylist", "polygons"}) {
      for (const auto* prim = m->FirstChildElement(kind); prim; prim = prim->NextSiblingElement(kind)) {
        int stride = 0, offset = 0;
        for (const auto* in = prim->FirstChildElement("input"); in; in = in->NextSiblingElement("input")) {
          const int o = in->IntAttribute("offset", 0);
          stride = std::max(stride, o + 1);
          if (in->Attribute("semantic", "VERTEX")) offset = o;
        }
        std::vector<int> sizes;
        if (std::string(kind) == "polylist")
          if (const auto* vc = prim->FirstChildElement("vcount"))
            for (double x : numbersOf(vc->GetText())) sizes.push_back(static_cast<int>(x));
        std::vector<std::vector<double>> polygons;
        for (const auto* p = prim->FirstChildElement("p"); p; p = p->NextSiblingElement("p")) polygons.push_back(numbersOf(p->GetText()));
        auto index = [&](const std::vector<double>& p, std::size_t corner) {
          const std::size_t at = corner * static_cast<std::size_t>(stride) + static_cast<std::size_t>(offset);
          if (at >= p.size()) fail(path, std::string("<") + kind + "> indices run short");
          const int i = static_cast<int>(p[at]);
          if (i < 0 || i >= count) fail(path, std::string("<") + kind + "> vertex index out of range");
          return base + i;
        };
        auto add = [&](const std::vector<double>& p, std::size_t first, int n) {
          for (int k = 1; k + 1 < n; ++k)
            mesh.triangles.emplace_back(index(p, first), index(p, first + static_cast<std::size_t>(k)),
                                        index(p, first + static_cast<std::size_t>(k) + 1));
        };
        if (stride == 0) fail(path, std::string("<") + kind + "> without inputs");
        if (std::string(kind) == "triangles") {
          for (const auto& p : polygons)
            for (std::size_t c = 0; c + 3 <= p.size() / static_cast<std::size_t>(stride); c += 3) add(p, c, 3);
        } else if (std::string(kind) == "polylist") {
          std::size_t c = 0;
          for (int n : sizes) {
            if (!polygons.empty()) add(polygons.front(), c, n);
            c += static_cast<std::size_t>(n);
          }
        } else {
          for (const auto& p : polygons) add(p, 0, static_cast<int>(p.size() / static_cast<std::size_t>(stride)));
        }
      }
    }
  }
}

}  // namespace

std::string resolveMeshPath(const std::string& uri, const std::string& urdf_path) {
  const fs::path dir = fs::absolute(fs::path(urdf_path)).parent_path();
  std::vector<fs::path> candidates;
  if (uri.rfind("package://", 0) == 0) {
    const std::string rest = uri.substr(10);
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash), inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (fs::path d = dir; !d.empty(); d = d.parent_path()) {
      if (d.filename() == package) candidates.push_back(d / inside);
      candidates.push_back(d / package / inside);
      if (d == d.parent_path()) break;
    }
    candidates.push_back(dir / inside);
  } else if (uri.rfind("file://", 0) == 0) {
    candidates.push_back(uri.substr(7));
  } else {
    const fs::path p(uri);
    candidates.push_back(p.is_absolute() ? p : dir / p);
  }
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c.string();
  }
  return "";
}

std::shared_ptr<const TriangleMesh> readMesh(const std::string& path, const Eigen::Vector3d& scale) {
  if (!scale.allFinite() || !(scale.array() != 0).all()) fail(path, "the scale must be finite and non-zero (negative: mirrored)");
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path, "cannot be read");
  std::ostringstream buffer;
  buffer << file.rdbuf();
  const std::string bytes = buffer.str();
  auto mesh = std::make_shared<TriangleMesh>();
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext == ".stl")
    readStl(path, bytes, *mesh);
  else if (ext == ".obj")
    readObj(path, bytes, *mesh);
  else if (ext == ".dae")
    readDae(path, bytes, *mesh);
  else
    fail(path, "unknown mesh format '" + ext + "' (MoT reads .stl, .obj and .dae)");
  if (mesh->triangles.empty()) fail(path, "no triangles");
  for (auto& v : mesh->vertices) {
    if (!v.allFinite()) fail(path, "a vertex is not finite");
    v = v.cwiseProduct(scale);
  }
  return mesh;
}

}  // namespace mot::collision
