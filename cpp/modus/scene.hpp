// The environment: boxes standing on the floor (walls are boxes too), optional floor
// bounds, the start pose and the goal region. Plain data; parsing is in scene_json.
#pragma once

#include <string>
#include <vector>

#include "modus/math.hpp"

namespace modus {

struct Box {
  double center_x = 0, center_z = 0;
  double half_x = 0, half_z = 0;  // half sizes along the box's own axes
  double height = 0;              // from the floor up
  double yaw = 0;                 // radians about +Y; change it with set_yaw
  double cos_yaw = 1, sin_yaw = 0;
  std::string name;  // "boxes[3]", "walls[0]": for messages

  void set_yaw(double radians) {
    yaw = radians;
    cos_yaw = std::cos(radians);
    sin_yaw = std::sin(radians);
  }

  // Squared distance from a point to the box (0 inside).
  double squared_distance(const Vec3& p) const;
  double bounding_radius() const;
  // Distance on the floor plan from (x, z) to the box's footprint (0 inside).
  double footprint_distance(double x, double z) const;
};

struct Scene {
  std::string name;
  std::vector<Box> boxes;
  bool has_bounds = false;
  double min_x = 0, min_z = 0, max_x = 0, max_z = 0;
  GroundPose start;
  double goal_x = 0, goal_z = 0, goal_radius = 0.25;

  bool inside_bounds(double x, double z, double margin) const;
};

// Squared distance from segment ab to the box.
double segment_box_squared_distance(const Vec3& a, const Vec3& b, const Box& box);

}  // namespace modus
