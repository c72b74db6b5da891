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

FootSlideMeter make_foot_slide_meter(const Skeleton& s, const FootJoints& feet,
                                     const std::vector<const Motion*>& database, double tolerance_m) {
  FootSlideMeter meter;
  meter.feet = feet;
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < 2; ++k) meter.contact_height[side][k] = std::numeric_limits<double>::max();
  for (const Motion* m : database) {
    const std::vector<Vec3> p = joint_positions(s, *m);
    for (int f = 0; f < m->frames(); ++f)
      for (int side = 0; side < 2; ++side) {
        const int joints[2] = {feet.heel[side], feet.toe[side]};
        for (int k = 0; k < 2; ++k)
          meter.contact_height[side][k] =
              std::min(meter.contact_height[side][k], p[static_cast<size_t>(f) * m->joint_count + joints[k]].y());
      }
  }
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < 2; ++k) meter.contact_height[side][k] += tolerance_m;
  return meter;
}

void tally_foot_slide(const Skeleton& s, const FootSlideMeter& meter, const Motion& motion, int first, int last,
                      SlideTally& tally) {
  tally.fps = motion.fps;
  std::vector<Vec3> a(s.size()), b(s.size());
  for (int f = first; f < last; ++f) {
    forward_kinematics(s, motion.root_positions[f], motion.pose(f), a.data());
    forward_kinematics(s, motion.root_positions[f + 1], motion.pose(f + 1), b.data());
    for (int side = 0; side < 2; ++side) {
      const int joints[2] = {meter.feet.heel[side], meter.feet.toe[side]};
      for (int k = 0; k < 2; ++k) {
        const Vec3& p = a[joints[k]];
        const Vec3& q = b[joints[k]];
        if (p.y() > meter.contact_height[side][k] || q.y() > meter.contact_height[side][k]) continue;
        tally.distance_m += planar_length(q.x() - p.x(), q.z() - p.z());
        tally.contact_steps++;
      }
    }
  }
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
