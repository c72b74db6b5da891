#include "modus/quality/motion_quality.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "modus/body/self_collision.hpp"

namespace modus {

CollisionReport check_collisions(const Skeleton& s, const JointMap& joints, const BodyModel& body, const Scene& scene,
                                 const Motion& motion, const std::vector<std::vector<double>>& door_angles) {
  CollisionReport report;
  std::vector<Vec3> wp(s.size());
  std::vector<Quat> wr(s.size());
  std::vector<Vec3> points;
  const std::vector<CapsulePair> pairs = self_collision_pairs(s, joints, body);
  std::vector<Box> obstacles = scene.boxes;
  for (int f = 0; f < motion.frames(); ++f) {
    obstacles.resize(scene.boxes.size());
    for (size_t d = 0; d < scene.doors.size(); ++d)
      obstacles.push_back(scene.doors[d].leaf_box(d < door_angles.size() ? door_angles[d][f] : 0.0));
    forward_kinematics(s, motion.root_positions[f], motion.pose(f), wp.data(), wr.data());
    capsule_points(s, body, wp.data(), wr.data(), points);
    bool hit = false;
    for (size_t c = 0; c < body.capsules.size() && !hit; ++c)
      for (const Box& box : obstacles)
        if (capsule_touches(points[2 * c], points[2 * c + 1], body.capsules[c].radius, box)) {
          if (report.first_frame < 0) report.first_frame = f, report.first_box = box.name;
          hit = true;
          break;
        }
    report.frames_in_collision += hit;
    const int pair = self_collision(body, pairs, points);
    if (pair >= 0) {
      if (report.self_collision_frames == 0) {
        report.first_self_frame = f;
        report.first_self_pair = s.joints[body.capsules[pairs[pair].a].joint_a].name + " / " +
                                 s.joints[body.capsules[pairs[pair].b].joint_a].name;
      }
      report.self_collision_frames++;
    }
  }
  return report;
}

QualityReport measure_quality(const Skeleton& s, const FootSlideMeter& meter, const Motion& motion) {
  QualityReport q;
  const int n = motion.frames(), J = motion.joint_count;
  if (n < 2) return q;
  SlideTally slide;
  tally_foot_slide(s, meter, motion, 0, n - 1, slide);
  q.foot_slide_mps = slide.mps();
  const std::vector<Vec3> p = joint_positions(s, motion);
  auto at = [&](int f, int j) -> const Vec3& { return p[static_cast<size_t>(f) * J + j]; };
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
