#include "modus/io/scene_json.hpp"

#include <cmath>

#include "modus/io/json_document.hpp"
#include "modus/io/task_json.hpp"

namespace modus {

SceneFile read_scene_file(const std::string& text, const std::string& source, const std::vector<std::string>& skills) {
  using nlohmann::json;
  const JsonDocument doc(text, source);
  const JsonFields top(doc);
  SceneFile file;
  Scene& scene = file.scene;
  scene.name = top.has("name") && top.get("name").is_string() ? top.get("name").get<std::string>() : source;
  if (top.has("description") && top.get("description").is_string())
    file.description = top.get("description").get<std::string>();

  if (top.has("boxes")) {
    const json& boxes = top.array("boxes");
    for (size_t i = 0; i < boxes.size(); ++i) {
      const std::string path = "boxes[" + std::to_string(i) + "]";
      const JsonFields f(doc, boxes[i], path);
      Box b;
      std::tie(b.center_x, b.center_z) = f.pair("center");
      const auto [sx, sz] = f.pair("size");
      if (!(sx > 0.0) || !(sz > 0.0)) f.fail(f.at("size"), "must be positive");
      b.half_x = sx / 2.0;
      b.half_z = sz / 2.0;
      b.height = f.positive("height", 1.0);
      b.set_yaw(deg_to_rad(f.number("yaw_deg", 0.0)));
      b.name = path;
      scene.boxes.push_back(b);
    }
  }
  if (top.has("walls")) {
    const json& walls = top.array("walls");
    for (size_t i = 0; i < walls.size(); ++i) {
      const std::string path = "walls[" + std::to_string(i) + "]";
      const JsonFields f(doc, walls[i], path);
      const auto [x0, z0] = f.pair("from");
      const auto [x1, z1] = f.pair("to");
      const double length = planar_length(x1 - x0, z1 - z0);
      if (length < 1e-6) f.fail(f.at("to"), "must differ from 'from'");
      const double thickness = f.positive("thickness", 0.1);
      Box b;
      b.center_x = (x0 + x1) / 2.0;
      b.center_z = (z0 + z1) / 2.0;
      // The wall's own x axis runs from 'from' to 'to'; it extends by half its thickness past both ends.
      b.set_yaw(std::atan2(-(z1 - z0), x1 - x0));
      b.half_x = length / 2.0 + thickness / 2.0;
      b.half_z = thickness / 2.0;
      b.height = f.positive("height", 2.4);
      b.name = path;
      scene.boxes.push_back(b);
    }
  }
  if (top.has("doors")) {
    const json& doors = top.array("doors");
    for (size_t i = 0; i < doors.size(); ++i) {
      const std::string path = "doors[" + std::to_string(i) + "]";
      const JsonFields f(doc, doors[i], path);
      Door d;
      d.name = path;
      std::tie(d.center_x, d.center_z) = f.pair("center");
      d.yaw = wrap_angle(deg_to_rad(f.number("facing_deg", 0.0)));
      d.width = f.positive("width", d.width);
      d.thickness = f.positive("thickness", d.thickness);
      d.height = f.positive("height", d.height);
      d.handle_height = f.positive("handle_height", d.handle_height);
      d.handle_offset = f.positive("handle_offset", d.handle_offset);
      d.handle_depth = f.positive("handle_depth", d.handle_depth);
      if (d.handle_offset >= d.width) f.fail(f.at("handle_offset"), "must be less than the width");
      if (d.handle_height >= d.height) f.fail(f.at("handle_height"), "must be less than the height");
      d.hinge = f.choice("hinge", "left", {"left", "right"}) == "left" ? HingeSide::Left : HingeSide::Right;
      d.opens = f.choice("opens", "push", {"push", "pull"}) == "push" ? OpenDirection::Push : OpenDirection::Pull;
      const double max_deg = f.positive("max_angle_deg", 100.0);
      if (max_deg > 180.0) f.fail(f.at("max_angle_deg"), "must be at most 180");
      d.max_angle = deg_to_rad(max_deg);
      scene.doors.push_back(d);
    }
  }
  if (top.has("bounds")) {
    const JsonFields f = top.object("bounds");
    std::tie(scene.min_x, scene.min_z) = f.pair("min");
    std::tie(scene.max_x, scene.max_z) = f.pair("max");
    if (!(scene.max_x > scene.min_x) || !(scene.max_z > scene.min_z)) f.fail("bounds", "max must exceed min");
    scene.has_bounds = true;
  }
  {
    const JsonFields f = top.object("start");
    GroundPose& start = file.query.start.pose;
    std::tie(start.x, start.z) = f.pair("position");
    start.heading = wrap_angle(deg_to_rad(f.number("heading_deg", 0.0)));
  }
  {
    const JsonFields f = top.object("goal");
    Goal& goal = file.query.goal;
    std::tie(goal.x, goal.z) = f.pair("position");
    goal.radius = f.positive("radius", goal.radius);
  }
  file.task = read_task(top, skills);
  return file;
}

}  // namespace modus
