#include "modus/motion_quality.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace modus {

CollisionReport check_collisions(const Skeleton& s, const BodyModel& body, const Scene& scene, const Motion& motion) {
  CollisionReport report;
  std::vector<Vec3> wp(s.size());
  std::vector<Quat> wr(s.size());
  for (int f = 0; f < motion.frames(); ++f) {
    forward_kinematics(s, motion.root_positions[f], motion.pose(f), wp.data(), wr.data());
    bool hit = false;
    for (const Capsule& c : body.capsules) {
      Vec3 a, b;
      capsule_endpoints(s, c, wp.data(), wr.data(), a, b);
      const Vec3 mid = 0.5 * (a + b);
      const double reach = 0.5 * (b - a).norm() + c.radius;
      for (const Box& box : scene.boxes) {
        // Far from the footprint or above the box: no contact possible.
        if (box.footprint_distance(mid.x(), mid.z()) > reach || mid.y() - reach > box.height) continue;
        if (segment_box_squared_distance(a, b, box) < c.radius * c.radius) {
          if (report.first_frame < 0) report.first_frame = f, report.first_box = box.name;
          hit = true;
          break;
        }
      }
      if (hit) break;
    }
    report.frames_in_collision += hit;
  }
  return report;
}

QualityReport measure_quality(const Skeleton& s, const FootJoints& feet, const Motion& motion) {
  QualityReport q;
  const int n = motion.frames(), J = motion.joint_count;
  if (n < 2) return q;
  const std::vector<Vec3> p = joint_positions(s, motion);
  auto at = [&](int f, int j) -> const Vec3& { return p[static_cast<size_t>(f) * J + j]; };
  double slide = 0.0;
  int contact_frames = 0;
  for (int side = 0; side < 2; ++side)
    for (int joint : {feet.heel[side], feet.toe[side]}) {
      double lowest = std::numeric_limits<double>::max();
      for (int f = 0; f < n; ++f) lowest = std::min(lowest, at(f, joint).y());
      for (int f = 0; f + 1 < n; ++f) {
        // On the ground: low at both ends of the step.
        if (at(f, joint).y() > lowest + 0.03 || at(f + 1, joint).y() > lowest + 0.03) continue;
        const Vec3 d = at(f + 1, joint) - at(f, joint);
        slide += planar_length(d.x(), d.z());
        contact_frames++;
      }
    }
  q.foot_slide_mps = contact_frames ? slide / contact_frames * motion.fps : 0.0;
  for (int f = 0; f + 1 < n; ++f) {
    q.max_root_step_m = std::max(q.max_root_step_m, (motion.root_positions[f + 1] - motion.root_positions[f]).norm());
    for (int j = 1; j < J; ++j) {
      const Vec3 rel = (at(f + 1, j) - at(f + 1, 0)) - (at(f, j) - at(f, 0));
      q.max_joint_speed_mps = std::max(q.max_joint_speed_mps, rel.norm() * motion.fps);
    }
  }
  return q;
}

}  // namespace modus
