// Measurements of a finished motion, independent of how it was made: collisions of the
// body capsules with the scene at every frame, foot sliding and pops.
#pragma once

#include <string>

#include "modus/body_model.hpp"
#include "modus/foot_plants.hpp"
#include "modus/motion.hpp"
#include "modus/scene.hpp"

namespace modus {

struct CollisionReport {
  int frames_in_collision = 0;
  int first_frame = -1;
  std::string first_box;  // the box the first collision touches
};

// Every frame, every capsule against every box (exact segment-to-box distance).
CollisionReport check_collisions(const Skeleton& skeleton, const BodyModel& body, const Scene& scene,
                                 const Motion& motion);

struct QualityReport {
  double foot_slide_mps = 0.0;       // mean horizontal speed of a foot joint while it is on the ground
  double max_joint_speed_mps = 0.0;  // fastest joint relative to the root: pops show up here
  double max_root_step_m = 0.0;      // largest root displacement between frames
};

QualityReport measure_quality(const Skeleton& skeleton, const FootJoints& feet, const Motion& motion);

}  // namespace modus
