#include "modus/synthesis/foot_lock.hpp"

#include <vector>

#include "modus/body/two_bone_ik.hpp"
#include "modus/core/easing.hpp"

namespace modus {
namespace {

// Horizontal correction per frame for one joint: pinned while below its contact height,
// fading out after it lifts.
std::vector<Vec3> pin_corrections(const std::vector<Vec3>& positions, double contact_height,
                                  const FootLockParams& params) {
  const int n = static_cast<int>(positions.size());
  std::vector<Vec3> c(n, Vec3::Zero());
  bool locked = false;
  Vec3 pin = Vec3::Zero(), released = Vec3::Zero();
  int released_at = -1;
  for (int f = 0; f < n; ++f) {
    const Vec3& p = positions[f];
    const bool contact = p.y() <= contact_height;
    if (contact && !locked) {
      // Land where the foot is now, correction of a fading release included.
      Vec3 fading = Vec3::Zero();
      if (released_at >= 0) fading = released * fade_out(static_cast<double>(f - released_at) / params.release_frames);
      pin = p + fading;
      locked = true;
    }
    if (locked && contact) {
      Vec3 d = pin - p;
      d.y() = 0.0;
      if (d.norm() <= params.max_correction_m) {
        c[f] = d;
        continue;
      }
    }
    if (locked) {
      locked = false;
      released = f > 0 ? c[f - 1] : Vec3::Zero();
      released_at = f - 1;
    }
    if (released_at >= 0) c[f] = released * fade_out(static_cast<double>(f - released_at) / params.release_frames);
  }
  return c;
}

}  // namespace

void lock_feet(const Skeleton& s, const FootSlideMeter& meter, Motion& motion, const FootLockParams& params,
               const std::vector<double>* share) {
  const int n = motion.frames(), J = motion.joint_count;
  const std::vector<Vec3> world = joint_positions(s, motion);
  for (int side = 0; side < 2; ++side) {
    const int heel = meter.feet.heel[side];
    std::vector<Vec3> heel_p(n);
    for (int f = 0; f < n; ++f) heel_p[f] = world[static_cast<size_t>(f) * J + heel];
    std::vector<Vec3> heel_c = pin_corrections(heel_p, meter.contact_height[side][0], params);
    if (share)
      for (int f = 0; f < n; ++f) heel_c[f] *= share[side][f];
    for (int f = 0; f < n; ++f)
      if (heel_c[f].squaredNorm() > 1e-12)
        solve_two_bone_ik(s, motion.root_positions[f], motion.pose(f), heel, heel_p[f] + heel_c[f]);
  }
}

}  // namespace modus
