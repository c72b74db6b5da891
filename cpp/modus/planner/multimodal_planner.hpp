// The multi-modal planner Pi(Sigma, Theta, lambda, tau) (paper §3): one search tree in which
// the skills compete. From the lowest-cost node of the frontier (f = g + w h, h the walking
// distance to the goal) it asks every skill lambda activates in the node's mode, and tau
// allows, for its partial motions, and adds them as children. A child in the goal mode whose
// root passes through the goal region is a solution: the goal test is the planner's, on the
// root path each partial motion comes with.
#pragma once

#include <memory>
#include <vector>

#include "modus/planner/plan_budget.hpp"
#include "modus/planner/plan_query.hpp"
#include "modus/planner/plan_types.hpp"
#include "modus/planner/search_params.hpp"
#include "modus/planner/skill.hpp"
#include "modus/planner/task.hpp"
#include "modus/world/scene.hpp"
#include "modus/world/world_state.hpp"

namespace modus {

// The search as an object that runs in slices, so that a single-threaded caller (the page's
// worker) can answer a Cancel between them. `skills[k]` is the skill the task's skills[k]
// names (Sigma in the task's order; one skill may serve several entries). The query's start
// names its graph node (std::invalid_argument otherwise). Skills, task, scene and worlds must
// outlive the search.
class MultimodalSearch {
 public:
  // `worlds`, when skills change the scene, lets the heuristic see the doors they leave open.
  MultimodalSearch(std::vector<Skill*> skills, const Task& task, const Scene& scene, const PlanQuery& query,
                   PlanBudget budget = {}, SearchParams params = {}, const WorldStates* worlds = nullptr);
  ~MultimodalSearch();
  // Searches for about `slice_ms`; true when the search has finished (result() is final).
  bool run(double slice_ms);
  void cancel();  // the next slice ends the search with reason "cancelled"
  bool done() const;
  PlanProgress progress() const;
  const PlanResult& result() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// The whole search in one call.
PlanResult plan_multimodal(std::vector<Skill*> skills, const Task& task, const Scene& scene, const PlanQuery& query,
                           PlanBudget budget = {}, SearchParams params = {});

}  // namespace modus
