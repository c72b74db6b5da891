#include "door_family.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "modus/core/math.hpp"
#include "modus/core/random.hpp"

namespace modus::problems {
namespace {

using nlohmann::json;

double uniform(Random& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }

// Places the local layout (x along the first wall, z toward the goal side, the first doorway at
// the origin) in the world: turned by `yaw` about +Y and moved by (tx, tz).
struct Placement {
  double yaw, tx, tz;
  json point(double x, double z) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {tx + c * x + s * z, tz - s * x + c * z};
  }
  double heading_deg(double local_heading_rad) const { return rad_to_deg(wrap_angle(local_heading_rad + yaw)); }
};

constexpr double kWallThickness = 0.1;
// The walls run this far either way from the first door: beyond the floor bounds however the
// layout is turned, so that a door is the only way through.
constexpr double kHalfLength = 11.0;
// The floor bounds: this far from the layout's middle along both world axes.
constexpr double kBoundsHalf = 7.0;
// Start and goal keep this far from walls and furniture (the body is about 0.5 m wide).
constexpr double kClearance = 0.6;

// Where the start or goal may not be: circles on the floor, in the layout's frame.
struct Keepout {
  double x, z, r;
};
bool clear(const std::vector<Keepout>& keep, double x, double z) {
  for (const Keepout& k : keep)
    if (std::hypot(x - k.x, z - k.z) < k.r + kClearance) return false;
  return true;
}

// A straight wall along local x at z, with doorways (centre x, width) cut out of it.
void add_wall(json& walls, const Placement& at, double z, std::vector<std::pair<double, double>> gaps) {
  std::sort(gaps.begin(), gaps.end());
  double x = -kHalfLength;
  auto piece = [&](double from, double to) {
    // A wall extends half its thickness past both ends: keep the doorway clear of it.
    const double a = from, b = to;
    if (b - a > 0.05)
      walls.push_back({{"from", at.point(a, z)}, {"to", at.point(b, z)}, {"thickness", kWallThickness}});
  };
  for (const auto& [cx, width] : gaps) {
    piece(x, cx - width / 2 - kWallThickness / 2);
    x = cx + width / 2 + kWallThickness / 2;
  }
  piece(x, kHalfLength);
}

json door_json(const Placement& at, double cx, double z, double width, double handle_height, double handle_offset,
               bool pull_from_start, bool hinge_right_from_start, bool front_toward_start) {
  // The file describes the door from its front. Seen from the start's side (facing +z), the
  // front facing the start keeps left and right; a front facing away swaps them, and swaps
  // push and pull.
  const bool right = front_toward_start ? hinge_right_from_start : !hinge_right_from_start;
  const bool pull = front_toward_start ? pull_from_start : !pull_from_start;
  const double front_heading = front_toward_start ? kPi : 0.0;  // the front normal: toward -z or +z
  return {{"center", at.point(cx, z)},
          {"facing_deg", at.heading_deg(front_heading)},
          {"width", width},
          {"height", 2.1},
          {"hinge", right ? "right" : "left"},
          {"opens", pull ? "pull" : "push"},
          {"handle_height", handle_height},
          {"handle_offset", handle_offset}};
}

json box_json(const Placement& at, double x, double z, double sx, double sz, double height, double yaw) {
  return {{"center", at.point(x, z)}, {"size", {sx, sz}}, {"height", height}, {"yaw_deg", at.heading_deg(yaw)}};
}

}  // namespace

std::string door_task_json() {
  return R"({
    "modes": ["locomotion", "reach", "open", "release"],
    "start_mode": "locomotion",
    "goal_mode": "locomotion",
    "next": {
      "locomotion": ["locomotion", "reach"],
      "reach": ["open"],
      "open": ["open", "release"],
      "release": ["locomotion"]
    },
    "skills": [
      {"skill": "locomotion", "from": ["locomotion", "release"], "to": "locomotion"},
      {"skill": "reach", "from": ["locomotion"], "to": "reach"},
      {"skill": "displace", "from": ["reach", "open"], "to": "open"},
      {"skill": "release", "from": ["open"], "to": "release"}
    ]
  })";
}

std::vector<DoorProblem> door_family(int count, uint64_t seed) {
  static const char* kLayouts[] = {"plain", "plain", "obstacles", "corner", "two doors", "same side"};
  static const double kWidths[] = {0.8, 0.9, 1.0, 1.1, 1.2};
  std::vector<DoorProblem> out;
  for (int i = 0; i < count; ++i) {
    Random rng(seed * 1000003ULL + static_cast<uint64_t>(i));
    DoorProblem p;
    p.name = "door-" + std::to_string(i);
    // Every kind in turn, so that a family of any size covers them evenly.
    p.layout = kLayouts[i % 6];
    p.width = kWidths[(i / 6) % 5];
    p.pull = (i / 2) % 2 == 1;
    p.hinge_right = (i / 4) % 2 == 1;
    p.handle_height = uniform(rng, 0.9, 1.1);
    p.handle_offset = uniform(rng, 0.05, 0.12);
    p.doors = p.layout == "two doors" ? 2 : 1;
    p.crosses = p.layout != "same side";
    const Placement at{uniform(rng, -kPi, kPi), uniform(rng, -5.0, 5.0), uniform(rng, -5.0, 5.0)};

    json scene;
    scene["name"] = p.name;
    scene["description"] = "generated door problem (" + p.layout + ", " + (p.pull ? "pull" : "push") + ", hinge " +
                           (p.hinge_right ? "right" : "left") + ")";
    json walls = json::array(), doors = json::array(), boxes = json::array();
    std::vector<Keepout> keep;
    doors.push_back(
        door_json(at, 0.0, 0.0, p.width, p.handle_height, p.handle_offset, p.pull, p.hinge_right, rng.uniform() < 0.5));
    double far_z = 0.0;  // the last wall before the goal
    if (p.layout == "two doors") {
      // A small room: a second wall 2.6-3.4 m on, its door anywhere along it within 1 m.
      far_z = uniform(rng, 2.6, 3.4);
      const double x2 = uniform(rng, -1.0, 1.0), w2 = kWidths[rng.below(5)];
      add_wall(walls, at, 0.0, {{0.0, p.width}});
      add_wall(walls, at, far_z, {{x2, w2}});
      doors.push_back(door_json(at, x2, far_z, w2, uniform(rng, 0.9, 1.1), uniform(rng, 0.05, 0.12),
                                rng.uniform() < 0.5, rng.uniform() < 0.5, rng.uniform() < 0.5));
    } else {
      add_wall(walls, at, 0.0, {{0.0, p.width}});
    }
    if (p.layout == "corner") {
      // A wall at right angles to the door's, on the start's side, just past one jamb.
      const double side = rng.uniform() < 0.5 ? -1.0 : 1.0;
      const double x = side * (p.width / 2 + kWallThickness + uniform(rng, 0.05, 0.3));
      const double length = uniform(rng, 1.5, 3.0);
      walls.push_back({{"from", at.point(x, 0.0)}, {"to", at.point(x, -length)}, {"thickness", kWallThickness}});
      for (double z = 0.0; z > -length; z -= 0.25) keep.push_back({x, z, 0.05});
    }
    if (p.layout == "obstacles") {
      // Furniture on the start's side near the door, clear of the doorway's way in (the leaf's
      // sweep and a corridor 1.3 m wide in front of it).
      const int n = 2 + rng.below(2);
      for (int k = 0, tries = 0; k < n && tries < 100; ++tries) {
        const double x = uniform(rng, -2.5, 2.5), z = -uniform(rng, 0.5, 2.5);
        const double sx = uniform(rng, 0.4, 1.0), sz = uniform(rng, 0.4, 0.8);
        const double r = 0.5 * std::hypot(sx, sz);
        if (std::abs(x) < 0.65 + r && z > -p.width - 0.6 - r) continue;  // in the sweep or the way in
        if (std::abs(x) < 0.65 + r && z > -1.8 - r) continue;
        boxes.push_back(box_json(at, x, z, sx, sz, uniform(rng, 0.7, 1.2), uniform(rng, -0.5, 0.5)));
        keep.push_back({x, z, r});
        ++k;
      }
    }
    // The start anywhere on its side, facing anywhere; the goal anywhere on the far side (or
    // on the start's own side, at least 1.5 m from the start); both clear of walls and furniture.
    double sx, sz, gx, gz;
    do {
      sx = uniform(rng, -2.5, 2.5), sz = -uniform(rng, 1.8, 3.5);
    } while (!clear(keep, sx, sz));
    do {
      if (p.crosses)
        gx = uniform(rng, -2.5, 2.5), gz = far_z + uniform(rng, 1.2, 3.0);
      else
        gx = uniform(rng, -2.5, 2.5), gz = -uniform(rng, 1.0, 3.5);
    } while (!clear(keep, gx, gz) || std::hypot(gx - sx, gz - sz) < 1.5);
    scene["walls"] = walls;
    scene["doors"] = doors;
    scene["boxes"] = boxes;
    const json c = at.point(0.0, far_z / 2);
    const double cx = c[0].get<double>(), cz = c[1].get<double>();
    scene["bounds"] = {{"min", {cx - kBoundsHalf, cz - kBoundsHalf}}, {"max", {cx + kBoundsHalf, cz + kBoundsHalf}}};
    scene["start"] = {{"position", at.point(sx, sz)}, {"heading_deg", at.heading_deg(uniform(rng, -kPi, kPi))}};
    scene["goal"] = {{"position", at.point(gx, gz)}, {"radius", 0.3}};
    scene["task"] = json::parse(door_task_json());
    p.scene = scene.dump(2);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace modus::problems
