// One plan, from asking to the report: made per plan with the character library it shares,
// it owns what a plan changes and keeps (the world states, the skills made for it from the
// registry, the search) and gives the plan's motion and report when the search is done.
#pragma once

#include <memory>
#include <vector>

#include "modus/character/character_library.hpp"
#include "modus/planner/multimodal_planner.hpp"
#include "modus/quality/plan_report.hpp"
#include "modus/skills/skill_params.hpp"
#include "modus/skills/skill_registry.hpp"

namespace modus {

// Everything one plan is asked with besides the character, the scene and the task, each part
// apart: the question, the budget, the search's tuning and the skills'.
struct PlanRequest {
  PlanQuery query;
  PlanBudget budget;
  SearchParams search;
  SkillParams skills;
  // Picks the start's graph node when the query names none, and seeds the skills' sampling.
  uint64_t seed = 1;
};

class PlanRun {
 public:
  // Makes the task's skills from the registry (std::invalid_argument for a name it lacks)
  // and sets the search up. InputError when the query's start names a node the graph lacks.
  PlanRun(std::shared_ptr<const CharacterLibrary> character, Scene scene, Task task, const SkillRegistry& registry,
          PlanRequest request);
  PlanRun(const PlanRun&) = delete;
  PlanRun& operator=(const PlanRun&) = delete;
  ~PlanRun();

  // Searches for about `slice_ms`; true when the search is done.
  bool run(double slice_ms);
  void cancel();
  bool done() const;
  PlanProgress progress() const;
  const PlanResult& result() const;
  // Once done: the plan's motion with every layer on, and the report of it (assembled and measured).
  AssembledPlan assemble() const;
  PlanReport report() const;

  const CharacterLibrary& character() const { return *character_; }
  const Scene& scene() const { return scene_; }
  const Task& task() const { return task_; }
  const PlanRequest& request() const { return request_; }
  // The states of the movable objects the skills made so far (for pictures and figures).
  const WorldStates& worlds() const { return worlds_; }

 private:
  std::shared_ptr<const CharacterLibrary> character_;
  const Scene scene_;
  const Task task_;
  const PlanRequest request_;
  WorldStates worlds_;
  Random skill_rng_;
  std::vector<std::unique_ptr<Skill>> skills_;  // one per skill name of the task
  std::vector<Skill*> sigma_;                   // per skill of the task
  std::unique_ptr<MultimodalSearch> search_;
};

}  // namespace modus
