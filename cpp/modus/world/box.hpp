// A box standing on the floor, turned about +Y: obstacles, walls and door leaves.
#pragma once

#include <string>

#include "modus/core/math.hpp"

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
  // The point of the box nearest to p.
  Vec3 closest_point(const Vec3& p) const;
  // Distance on the floor plan from (x, z) to the box's footprint (0 inside).
  double footprint_distance(double x, double z) const;
};

// Squared distance from segment ab to the box.
double segment_box_squared_distance(const Vec3& a, const Vec3& b, const Box& box);

// True when the capsule around segment ab comes closer than `radius` to the box (a cheap
// footprint test first).
bool capsule_touches(const Vec3& a, const Vec3& b, double radius, const Box& box);

}  // namespace modus
