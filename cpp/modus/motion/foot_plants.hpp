// Foot plants: when each foot is on the ground, from heel and toe height and speed.
#pragma once

#include <vector>

#include "modus/core/side.hpp"
#include "modus/motion/motion.hpp"
#include "modus/motion/skeleton.hpp"

namespace modus {

// The joints foot plants are detected on (the joint map places them).
struct FootJoints {
  int heel[2] = {-1, -1};  // ankle joints, left and right
  int toe[2] = {-1, -1};
};

struct PlantParams {
  double height_tolerance_m = 0.05;   // above the joint's lowest height in the clip
  double speed_threshold_mps = 0.45;  // horizontal speed
  int min_plant_frames = 5;
  int max_gap_frames = 4;  // gaps shorter than this inside a plant are filled (noise)
};

struct FootPlant {
  Side side;
  int first_frame;  // the foot lands
  int last_frame;   // the foot leaves
};

// Plants of both feet, ordered by first frame. A plant already under way at the clip's first
// frame has no landing in the clip and is left out.
std::vector<FootPlant> detect_foot_plants(const Skeleton& skeleton, const Motion& motion, const FootJoints& feet,
                                          const PlantParams& params);

}  // namespace modus
