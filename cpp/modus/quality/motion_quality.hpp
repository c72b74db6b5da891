// Measurements of a finished motion, independent of how it was made: collisions of the
// body capsules with the scene at every frame, foot sliding and pops.
#pragma once

#include <string>
#include <vector>

#include "modus/body/body_model.hpp"
#include "modus/body/joint_map.hpp"
#include "modus/motion/foot_slide_meter.hpp"
#include "modus/motion/motion.hpp"
#include "modus/world/scene.hpp"

namespace modus {

struct CollisionReport {
  int frames_in_collision = 0;
  int first_frame = -1;
  std::string first_box;          // the box the first collision touches
  int self_collision_frames = 0;  // frames where an arm goes into the torso or a leg
  int first_self_frame = -1;
  std::string first_self_pair;
};

// Every frame, every capsule against every box and every door leaf at its angle of the frame
// (door_angles[door][frame]; doors without a track stay closed), exact segment-to-box
// distance; and the arms against the body (self_collision_pairs).
CollisionReport check_collisions(const Skeleton& skeleton, const JointMap& joints, const BodyModel& body,
                                 const Scene& scene, const Motion& motion,
                                 const std::vector<std::vector<double>>& door_angles = {});

struct QualityReport {
  double foot_slide_mps = 0.0;       // mean horizontal speed of a foot joint while it is on the ground
  double max_joint_speed_mps = 0.0;  // fastest joint relative to the root: pops show up here
  double max_root_step_m = 0.0;      // largest root displacement between frames
};

QualityReport measure_quality(const Skeleton& skeleton, const FootSlideMeter& meter, const Motion& motion);

}  // namespace modus
