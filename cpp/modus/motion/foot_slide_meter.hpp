// Foot sliding: how far the heel and toe joints move over the floor while they are on it (below
// their lowest height in the database plus a tolerance, at both ends of a frame step). One
// contact height for every motion measured, so that plans and source clips compare fairly;
// foot locking pins the heels by the same heights.
#pragma once

#include <vector>

#include "modus/motion/foot_plants.hpp"
#include "modus/motion/motion.hpp"
#include "modus/motion/skeleton.hpp"

namespace modus {

struct FootSlideMeter {
  FootJoints feet;
  double contact_height[2][2] = {};  // [side][0 heel, 1 toe]
};

FootSlideMeter make_foot_slide_meter(const Skeleton& skeleton, const FootJoints& feet,
                                     const std::vector<const Motion*>& database, double tolerance_m = 0.03);

struct SlideTally {
  double distance_m = 0.0;
  int contact_steps = 0;  // frame steps of one joint on the ground
  double fps = 60.0;
  double mps() const { return contact_steps ? distance_m / contact_steps * fps : 0.0; }
};

// Adds frames [first, last] of a motion to a tally.
void tally_foot_slide(const Skeleton& skeleton, const FootSlideMeter& meter, const Motion& motion, int first, int last,
                      SlideTally& tally);

}  // namespace modus
