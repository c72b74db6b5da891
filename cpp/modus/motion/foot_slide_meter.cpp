#include "modus/motion/foot_slide_meter.hpp"

#include <algorithm>
#include <limits>

namespace modus {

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
  std::vector<Quat> r(s.size());
  for (int f = first; f < last; ++f) {
    forward_kinematics(s, motion.root_positions[f], motion.pose(f), a.data(), r.data());
    forward_kinematics(s, motion.root_positions[f + 1], motion.pose(f + 1), b.data(), r.data());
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

}  // namespace modus
