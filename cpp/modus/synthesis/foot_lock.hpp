// Footskate cleanup: while a heel is on the floor it is pinned where it landed, by leg IK;
// when it lifts, the correction fades out. This removes the sliding that transitions and
// their blends add to the source motion. (Pinning the toe too, by turning the foot, popped
// when heel and toe pins disagreed: left for later.)
#pragma once

#include <vector>

#include "modus/motion/foot_slide_meter.hpp"
#include "modus/motion/motion.hpp"

namespace modus {

struct FootLockParams {
  int release_frames = 12;         // frames over which a correction fades after the foot lifts
  double max_correction_m = 0.06;  // a lock pulling further than this is let go (a pivoting foot)
};

// `share[side]`, when given, scales each frame's correction of that side's heel (0 none, 1 all).
void lock_feet(const Skeleton& skeleton, const FootSlideMeter& meter, Motion& motion, const FootLockParams& params = {},
               const std::vector<double>* share = nullptr);

}  // namespace modus
