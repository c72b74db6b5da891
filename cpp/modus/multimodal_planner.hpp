// The multi-modal planner Pi(Sigma, Theta, lambda, tau) (paper §3): one search tree in which
// the skills compete. From the lowest-cost node of the frontier (f = g + w h, h the walking
// distance to the goal) it asks every skill lambda activates in the node's mode, and tau
// allows, for its partial motions, and adds them as children. A child in the goal mode whose
// motion passes through the goal region is a solution.
#pragma once

#include <memory>
#include <vector>

#include "modus/motion_graph.hpp"
#include "modus/plan_types.hpp"
#include "modus/scene.hpp"
#include "modus/skill.hpp"
#include "modus/task.hpp"

namespace modus {

// `skills` is Sigma; the task's skills name them. Throws std::invalid_argument when the task
// names a skill that is not in the set.
PlanResult plan_multimodal(const std::vector<Skill*>& skills, const Task& task, const MotionGraph& graph,
                           const Scene& scene, const PlanRequest& request);

// Locomotion only: Sigma = {sigma_loc}, one mode.
PlanResult plan_locomotion(const MotionGraph& graph, const Scene& scene, const PlanRequest& request);

}  // namespace modus
