#include "modus/io/scene_geometry_json.hpp"

namespace modus {
namespace {

// The opening angles each door's pose is given at, as shares of its widest.
constexpr double kPoseShares[] = {0.0, 0.25, 0.5, 1.0};

nlohmann::json box_json(const Box& b) {
  return {{"name", b.name},
          {"center", {b.center_x, b.center_z}},
          {"half_size", {b.half_x, b.half_z}},
          {"height", b.height},
          {"yaw", b.yaw}};
}

// The footprint's corners, counter-clockwise from the box's -x, -z corner in its own frame.
nlohmann::json corners_json(const Box& b) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [sx, sz] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
    const double lx = sx * b.half_x, lz = sz * b.half_z;
    out.push_back({b.center_x + b.cos_yaw * lx + b.sin_yaw * lz, b.center_z - b.sin_yaw * lx + b.cos_yaw * lz});
  }
  return out;
}

nlohmann::json point_json(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

nlohmann::json scene_geometry_json(const Scene& scene) {
  nlohmann::json boxes = nlohmann::json::array(), doors = nlohmann::json::array();
  for (const Box& b : scene.boxes) boxes.push_back(box_json(b));
  for (const Door& d : scene.doors) {
    const double closed_yaw = d.leaf_box(0.0).yaw;
    const double turn = wrap_angle(d.leaf_box(0.1).yaw - closed_yaw) > 0.0 ? 1.0 : -1.0;
    nlohmann::json poses = nlohmann::json::array();
    for (double share : kPoseShares) {
      const double a = share * d.max_angle;
      const Box leaf = d.leaf_box(a);
      poses.push_back({{"angle", a},
                       {"leaf", box_json(leaf)},
                       {"corners", corners_json(leaf)},
                       {"handle", point_json(d.handle_point(a, DoorFace::Front))},
                       {"back_handle", point_json(d.handle_point(a, DoorFace::Back))}});
    }
    doors.push_back({{"name", d.name},
                     {"width", d.width},
                     {"thickness", d.thickness},
                     {"height", d.height},
                     {"max_angle", d.max_angle},
                     {"handle_depth", d.handle_depth},
                     {"hinge", point_json(d.hinge_point())},
                     {"closed_yaw", closed_yaw},
                     {"opening_turn", turn},
                     {"poses", poses}});
  }
  nlohmann::json bounds = nullptr;
  if (scene.has_bounds) bounds = {{"min", {scene.min_x, scene.min_z}}, {"max", {scene.max_x, scene.max_z}}};
  return {{"name", scene.name}, {"bounds", bounds}, {"boxes", boxes}, {"doors", doors}};
}

}  // namespace modus
