#include "modus/io/mannequin_glb.hpp"

#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

namespace modus {
namespace {

struct MeshData {
  std::vector<float> positions, normals, colors, weights;
  std::vector<uint16_t> joints;
  std::vector<uint32_t> indices;
};

// Left limbs warm, right limbs cool, the trunk grey.
Vec3 side_color(const JointMap& joints, int joint) {
  Side side;
  if (!joints.sided(joint, side)) return {0.82, 0.83, 0.86};
  return side == Side::Left ? Vec3(0.93, 0.55, 0.30) : Vec3(0.30, 0.62, 0.80);
}

// A capsule from a to b of radius r, every vertex bound to `joint`.
void add_capsule(MeshData& m, const Vec3& a, const Vec3& b, double r, int joint, const Vec3& color) {
  const int around = 12, rings = 4;  // rings per hemisphere
  Vec3 axis = b - a;
  const double length = axis.norm();
  axis = length > 1e-9 ? Vec3(axis / length) : Vec3::UnitY();
  const Vec3 u = (std::abs(axis.y()) < 0.9 ? axis.cross(Vec3::UnitY()) : axis.cross(Vec3::UnitX())).normalized();
  const Vec3 v = axis.cross(u);
  const uint32_t base = static_cast<uint32_t>(m.positions.size() / 3);
  // Latitudes from -90 (at a) to +90 (at b) degrees; the cylinder joins the two middle rings.
  std::vector<std::pair<double, const Vec3*>> lat;
  for (int i = 0; i <= rings; ++i) lat.push_back({-kPi / 2 + (kPi / 2) * i / rings, &a});
  for (int i = 0; i <= rings; ++i) lat.push_back({(kPi / 2) * i / rings, &b});
  for (auto [phi, centre] : lat)
    for (int k = 0; k <= around; ++k) {
      const double theta = 2.0 * kPi * k / around;
      const Vec3 n = std::cos(phi) * (std::cos(theta) * u + std::sin(theta) * v) + std::sin(phi) * axis;
      const Vec3 p = *centre + r * n;
      for (int c = 0; c < 3; ++c) {
        m.positions.push_back(static_cast<float>(p[c]));
        m.normals.push_back(static_cast<float>(n[c]));
        m.colors.push_back(static_cast<float>(color[c]));
      }
      m.joints.insert(m.joints.end(), {static_cast<uint16_t>(joint), 0, 0, 0});
      m.weights.insert(m.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    }
  const uint32_t stride = around + 1;
  for (uint32_t i = 0; i + 1 < lat.size(); ++i)
    for (uint32_t k = 0; k < static_cast<uint32_t>(around); ++k) {
      const uint32_t p0 = base + i * stride + k, p1 = p0 + 1, q0 = p0 + stride, q1 = q0 + 1;
      m.indices.insert(m.indices.end(), {p0, q0, p1, p1, q0, q1});
    }
}

class BinaryBuffer {
 public:
  template <class T>
  int add(const std::vector<T>& data, nlohmann::json& views, int target) {
    while (bytes_.size() % 4) bytes_.push_back(0);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", bytes_.size()}, {"byteLength", data.size() * sizeof(T)}};
    if (target) view["target"] = target;
    const auto* p = reinterpret_cast<const uint8_t*>(data.data());
    bytes_.insert(bytes_.end(), p, p + data.size() * sizeof(T));
    views.push_back(view);
    return static_cast<int>(views.size()) - 1;
  }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

}  // namespace

std::vector<uint8_t> make_mannequin_glb(const Skeleton& s, const JointMap& joints, const BodyModel& body) {
  const int J = s.size();
  std::vector<Vec3> rest(J);
  const std::vector<Quat> identity(J, Quat::Identity());
  std::vector<Quat> rest_rot(J);
  forward_kinematics(s, Vec3::Zero(), identity.data(), rest.data(), rest_rot.data());

  MeshData mesh;
  for (const Capsule& c : body.capsules) {
    Vec3 a, b;
    capsule_endpoints(s, c, rest.data(), rest_rot.data(), a, b);
    add_capsule(mesh, a, b, c.radius, c.joint_a, side_color(joints, c.to_end_site ? c.joint_a : c.joint_b));
  }
  std::vector<float> ibm;
  for (int j = 0; j < J; ++j) {
    const float m[16] = {1,
                         0,
                         0,
                         0,
                         0,
                         1,
                         0,
                         0,
                         0,
                         0,
                         1,
                         0,
                         static_cast<float>(-rest[j].x()),
                         static_cast<float>(-rest[j].y()),
                         static_cast<float>(-rest[j].z()),
                         1};
    ibm.insert(ibm.end(), m, m + 16);
  }

  using nlohmann::json;
  json views = json::array(), accessors = json::array();
  BinaryBuffer bin;
  auto accessor = [&](int view, int component, size_t count, const char* type) {
    accessors.push_back({{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}});
    return static_cast<int>(accessors.size()) - 1;
  };
  const size_t vertices = mesh.positions.size() / 3;
  const int pos = accessor(bin.add(mesh.positions, views, 34962), 5126, vertices, "VEC3");
  {
    std::vector<float> lo(3, 1e30f), hi(3, -1e30f);
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], mesh.positions[i]);
      hi[i % 3] = std::max(hi[i % 3], mesh.positions[i]);
    }
    accessors[pos]["min"] = lo;
    accessors[pos]["max"] = hi;
  }
  const int nor = accessor(bin.add(mesh.normals, views, 34962), 5126, vertices, "VEC3");
  const int col = accessor(bin.add(mesh.colors, views, 34962), 5126, vertices, "VEC3");
  const int jnt = accessor(bin.add(mesh.joints, views, 34962), 5123, vertices, "VEC4");
  const int wgt = accessor(bin.add(mesh.weights, views, 34962), 5126, vertices, "VEC4");
  const int idx = accessor(bin.add(mesh.indices, views, 34963), 5125, mesh.indices.size(), "SCALAR");
  const int inv = accessor(bin.add(ibm, views, 0), 5126, static_cast<size_t>(J), "MAT4");

  json nodes = json::array();
  for (int j = 0; j < J; ++j) {
    json node = {{"name", s.joints[j].name},
                 {"translation", {s.joints[j].offset.x(), s.joints[j].offset.y(), s.joints[j].offset.z()}}};
    json children = json::array();
    for (int c = 0; c < J; ++c)
      if (s.joints[c].parent == j) children.push_back(c);
    if (!children.empty()) node["children"] = children;
    nodes.push_back(node);
  }
  nodes.push_back({{"name", "MannequinMesh"}, {"mesh", 0}, {"skin", 0}});
  json joint_list = json::array();
  for (int j = 0; j < J; ++j) joint_list.push_back(j);

  json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", "modus mannequin"}}},
      {"scene", 0},
      {"scenes", {{{"name", "Mannequin"}, {"nodes", {0, J}}}}},
      {"nodes", nodes},
      {"meshes",
       {{{"name", "Mannequin"},
         {"primitives",
          {{{"attributes",
             {{"POSITION", pos}, {"NORMAL", nor}, {"COLOR_0", col}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wgt}}},
            {"indices", idx},
            {"material", 0}}}}}}},
      {"materials",
       {{{"name", "Mannequin"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.65}}}}}},
      {"skins", {{{"joints", joint_list}, {"inverseBindMatrices", inv}, {"skeleton", 0}}}},
      {"accessors", accessors},
      {"bufferViews", views},
      {"buffers", {{{"byteLength", bin.bytes().size()}}}},
  };
  std::string text = gltf.dump();
  while (text.size() % 4) text.push_back(' ');
  std::vector<uint8_t>& data = bin.bytes();
  while (data.size() % 4) data.push_back(0);

  std::vector<uint8_t> out;
  put_u32(out, 0x46546C67);  // "glTF"
  put_u32(out, 2);
  put_u32(out, static_cast<uint32_t>(12 + 8 + text.size() + 8 + data.size()));
  put_u32(out, static_cast<uint32_t>(text.size()));
  put_u32(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), text.begin(), text.end());
  put_u32(out, static_cast<uint32_t>(data.size()));
  put_u32(out, 0x004E4942);  // "BIN\0"
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

}  // namespace modus
