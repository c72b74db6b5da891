#include "modus/world/door.hpp"

#include <algorithm>
#include <cmath>

namespace modus {

Vec3 Door::hinge_to_edge() const {
  // Looking at the front (facing -front), the viewer's right is front x up.
  const Vec3 right = front().cross(Vec3::UnitY()) * -1.0;
  return hinge == HingeSide::Left ? right : Vec3(-right);
}

Vec3 Door::hinge_point() const { return Vec3(center_x, 0.0, center_z) - 0.5 * width * hinge_to_edge(); }

Vec3 Door::leaf_direction(double angle) const {
  // Push swings the free edge to the back (-front), pull to the front.
  const Vec3 swing = opens == OpenDirection::Push ? Vec3(-front()) : front();
  return std::cos(angle) * hinge_to_edge() + std::sin(angle) * swing;
}

Quat Door::leaf_turn(double angle) const {
  // yaw_quat(a) turns hinge_to_edge toward -front for positive a exactly when front is its left.
  const Quat plus = yaw_quat(angle);
  return (plus * hinge_to_edge() - leaf_direction(angle)).norm() < 1e-9 ? plus : yaw_quat(-angle);
}

Vec3 Door::leaf_front(double angle) const {
  // The front normal turns with the leaf, in the same plane and by the same angle.
  const Vec3 e = opens == OpenDirection::Push ? hinge_to_edge() : Vec3(-hinge_to_edge());
  return std::cos(angle) * front() + std::sin(angle) * e;
}

Box Door::leaf_box(double angle) const {
  const Vec3 d = leaf_direction(angle);
  const Vec3 c = hinge_point() + 0.5 * width * d;
  Box b;
  b.center_x = c.x();
  b.center_z = c.z();
  b.half_x = 0.5 * width;
  b.half_z = 0.5 * thickness;
  b.height = height;
  // The box's own x axis runs along the leaf: (cos yaw, -sin yaw) = d.
  b.set_yaw(std::atan2(-d.z(), d.x()));
  b.name = name;
  return b;
}

Vec3 Door::handle_point(double angle, DoorFace face) const {
  const double out = face == DoorFace::Front ? 1.0 : -1.0;
  Vec3 p = hinge_point() + (width - handle_offset) * leaf_direction(angle) +
           (out * (0.5 * thickness + handle_depth)) * leaf_front(angle);
  p.y() = handle_height;
  return p;
}

DoorFace Door::face_of(double x, double z, double angle, double* distance) const {
  const Vec3 h = hinge_point();
  const double along = (x - h.x()) * leaf_front(angle).x() + (z - h.z()) * leaf_front(angle).z();
  if (distance) *distance = std::abs(along);
  return along >= 0.0 ? DoorFace::Front : DoorFace::Back;
}

double Door::angle_toward(const Vec3& point) const {
  const Vec3 h = hinge_point();
  const Vec3 v(point.x() - h.x(), 0.0, point.z() - h.z());
  const Vec3 swing = opens == OpenDirection::Push ? Vec3(-front()) : front();
  const double a = std::atan2(v.dot(swing), v.dot(hinge_to_edge()));
  return std::clamp(a, 0.0, max_angle);
}

double front_distance(const Door& door, double x, double z) {
  const Vec3 f = door.front();
  return (x - door.center_x) * f.x() + (z - door.center_z) * f.z();
}

}  // namespace modus
