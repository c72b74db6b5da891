#include "modus/io/scene_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "modus/core/input_error.hpp"

namespace modus {
namespace {

using nlohmann::json;

// Reads fields of one JSON object, naming the field path in every error.
class Fields {
 public:
  Fields(const json& j, std::string path, const std::string& source) : j_(j), path_(std::move(path)), source_(source) {
    if (!j_.is_object()) fail(path_, "must be an object");
  }
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(source_, 0, "field '" + field + "' " + what);
  }
  std::string at(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const char* key) const { return j_.contains(key); }
  const json& get(const char* key) const {
    if (!j_.contains(key)) fail(at(key), "is missing");
    return j_[key];
  }
  double number(const char* key) const { return as_number(get(key), at(key)); }
  double number(const char* key, double fallback) const { return has(key) ? number(key) : fallback; }
  double positive(const char* key, double fallback) const {
    const double v = number(key, fallback);
    if (!(v > 0.0)) fail(at(key), "must be positive");
    return v;
  }
  // A [x, z] pair.
  std::pair<double, double> pair(const char* key) const {
    const json& v = get(key);
    if (!v.is_array() || v.size() != 2) fail(at(key), "must be an array [x, z] of two numbers");
    return {as_number(v[0], at(key) + "[0]"), as_number(v[1], at(key) + "[1]")};
  }
  // One of a few words.
  std::string choice(const char* key, const std::string& fallback, std::initializer_list<const char*> allowed) const {
    if (!has(key)) return fallback;
    const json& v = get(key);
    std::string list;
    for (const char* a : allowed) {
      if (v.is_string() && v.get<std::string>() == a) return a;
      list += (list.empty() ? "'" : ", '") + std::string(a) + "'";
    }
    fail(at(key), "must be one of " + list);
  }
  double as_number(const json& v, const std::string& field) const {
    if (!v.is_number()) fail(field, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(field, "must be finite");
    if (std::abs(d) > 1e4) fail(field, "is out of range (more than 10 km)");
    return d;
  }

 private:
  const json& j_;
  std::string path_;
  const std::string& source_;
};

}  // namespace

Scene parse_scene_json(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into a line for the message.
    const size_t byte = std::min(e.byte, text.size());
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
    std::string what = e.what();
    const size_t colon = what.rfind(": ");
    throw InputError(source, line, "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
  }
  const Fields top(root, "", source);
  Scene scene;
  scene.name = top.has("name") && top.get("name").is_string() ? top.get("name").get<std::string>() : source;

  if (top.has("boxes")) {
    const json& boxes = top.get("boxes");
    if (!boxes.is_array()) top.fail("boxes", "must be an array");
    for (size_t i = 0; i < boxes.size(); ++i) {
      const std::string path = "boxes[" + std::to_string(i) + "]";
      const Fields f(boxes[i], path, source);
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
    const json& walls = top.get("walls");
    if (!walls.is_array()) top.fail("walls", "must be an array");
    for (size_t i = 0; i < walls.size(); ++i) {
      const std::string path = "walls[" + std::to_string(i) + "]";
      const Fields f(walls[i], path, source);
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
    const json& doors = top.get("doors");
    if (!doors.is_array()) top.fail("doors", "must be an array");
    for (size_t i = 0; i < doors.size(); ++i) {
      const std::string path = "doors[" + std::to_string(i) + "]";
      const Fields f(doors[i], path, source);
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
    const Fields f(top.get("bounds"), "bounds", source);
    std::tie(scene.min_x, scene.min_z) = f.pair("min");
    std::tie(scene.max_x, scene.max_z) = f.pair("max");
    if (!(scene.max_x > scene.min_x) || !(scene.max_z > scene.min_z)) f.fail("bounds", "max must exceed min");
    scene.has_bounds = true;
  }
  {
    const Fields f(top.get("start"), "start", source);
    std::tie(scene.start.x, scene.start.z) = f.pair("position");
    scene.start.heading = wrap_angle(deg_to_rad(f.number("heading_deg", 0.0)));
  }
  {
    const Fields f(top.get("goal"), "goal", source);
    std::tie(scene.goal_x, scene.goal_z) = f.pair("position");
    scene.goal_radius = f.positive("radius", 0.25);
  }
  return scene;
}

}  // namespace modus
