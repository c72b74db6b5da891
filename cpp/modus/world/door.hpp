// A hinged door: a leaf turning about a vertical hinge in a doorway, with a handle near its
// free edge. Plain geometry: where the leaf and the handle are at an opening angle.
#pragma once

#include <string>

#include "modus/core/math.hpp"
#include "modus/world/box.hpp"

namespace modus {

enum class HingeSide { Left, Right };     // as seen from the door's front
enum class OpenDirection { Push, Pull };  // as seen from the front: away from or toward the viewer
enum class DoorFace { Front, Back };      // each face has its lever handle

struct Door {
  std::string name;                   // "doors[0]"
  double center_x = 0, center_z = 0;  // middle of the doorway, on the floor
  double yaw = 0;                     // the front faces the direction (sin yaw, cos yaw): heading convention
  double width = 0.9, thickness = 0.04, height = 2.0;
  double handle_height = 1.0;
  double handle_offset = 0.08;  // from the free edge along the leaf
  double handle_depth = 0.07;   // how far the grip stands off the leaf's face
  HingeSide hinge = HingeSide::Left;
  OpenDirection opens = OpenDirection::Push;
  double max_angle = deg_to_rad(100.0);

  // Unit vectors on the floor: the front normal (toward the front side) and the closed leaf's
  // direction from the hinge to its free edge.
  Vec3 front() const { return {std::sin(yaw), 0.0, std::cos(yaw)}; }
  Vec3 hinge_to_edge() const;
  Vec3 hinge_point() const;  // on the floor, on the leaf's mid-plane
  // The leaf's direction from the hinge at an opening angle (radians, 0 closed).
  Vec3 leaf_direction(double angle) const;
  // The leaf's turn about +Y at an angle (maps the closed leaf onto the open one).
  Quat leaf_turn(double angle) const;
  // The leaf's front face normal at an angle.
  Vec3 leaf_front(double angle) const;
  // The leaf as a box at an angle.
  Box leaf_box(double angle) const;
  // Where a handle's grip is at an angle: the front face's, or the back face's.
  Vec3 handle_point(double angle, DoorFace face = DoorFace::Front) const;
  // The face of the leaf, standing at an angle, on a floor point's side, and how far the point
  // is from the leaf's mid-plane.
  DoorFace face_of(double x, double z, double angle, double* distance = nullptr) const;
  // True when the leaf swings toward that face's side (whoever stands there pulls it).
  bool opens_toward(DoorFace face) const { return (opens == OpenDirection::Pull) == (face == DoorFace::Front); }
  // The opening angle at which the handle would be nearest a point (clamped to [0, max]).
  double angle_toward(const Vec3& point) const;
};

// Signed distance of a floor point from the doorway plane, positive on the front side.
double front_distance(const Door& door, double x, double z);

}  // namespace modus
