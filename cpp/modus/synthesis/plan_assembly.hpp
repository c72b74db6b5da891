// A plan's motion with every layer on: the steps' frames one after another, the feet locked,
// then each skill's layer laid by the skill that planned it (arms, spine, the doors it moves,
// the hand's contact), and the mode each frame was made in. The planner tested the legs where
// the data has them: where locking a heel would push a leg into a box or a door leaf, that
// heel's correction fades out around those frames.
#pragma once

#include <vector>

#include "modus/character/character_library.hpp"
#include "modus/motion/layered_motion.hpp"
#include "modus/planner/plan_types.hpp"
#include "modus/planner/skill.hpp"
#include "modus/planner/task.hpp"
#include "modus/world/scene.hpp"

namespace modus {

struct AssembledPlan {
  LayeredMotion layered;           // the motion, its door tracks and hand contact per frame
  std::vector<int> step_of_frame;  // which plan step made each frame (-1 for the first frame)
  std::vector<int> frame_modes;    // per frame: the mode it was made in
};

// `skills[k]` lays the layers of the steps of the task's skill k.
AssembledPlan assemble(const CharacterLibrary& character, const PlanResult& plan,
                       const std::vector<const Skill*>& skills, const Task& task, const Scene& scene);

}  // namespace modus
