// The front ends' facade (CLI, WebAssembly): the clips of a character and the library built
// from them, the scene and the task to plan in, the skill registry, and the plan under way or
// the last one's report. Each plan is a PlanRun of its own on the shared library.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "modus/character/character_library.hpp"
#include "modus/io/motion_import.hpp"
#include "modus/session/plan_run.hpp"

namespace modus {

class PlanningSession {
 public:
  PlanningSession();  // the built-in skills registered

  // The character: clips, then its library built (or its graph loaded from a graph file).
  // Changing the clips, the library, the scene or the task abandons a plan under way.
  void add_clip(const std::string& name, const std::string& label, const std::string& bvh_text,
                const ImportOptions& options = {});
  void clear_clips();
  const Database& clips() const { return clips_; }
  // Builds the library of the clips added so far; returns the build time in milliseconds. A
  // library that fails to build (InputError) leaves the current one in place.
  double build_graph(const GraphParams& params = {});
  // The same with the graph read from a file saved with save_graph (throws InputError).
  double load_graph(const std::vector<uint8_t>& bytes, const std::string& source);
  bool has_graph() const { return character_ != nullptr; }
  const CharacterLibrary& character() const;
  std::shared_ptr<const CharacterLibrary> character_library() const { return character_; }

  // The problem.
  void set_scene(const Scene& scene);
  const Scene& scene() const { return scene_; }
  bool has_scene() const { return has_scene_; }
  void set_task(const Task& task);
  const Task& task() const { return task_; }
  // Sigma: the skills a task may name, the built-in ones and any registered here (which
  // abandons a plan under way).
  void register_skill(const std::string& name, SkillFactory make);
  const SkillRegistry& skills() const { return registry_; }

  // Plans the request's query (its start honoured) in the scene with the task. Requires a
  // library and a scene (std::logic_error otherwise).
  const PlanReport& plan(PlanRequest request);
  // The same in slices: begin, then continue until it returns true (the report is then in
  // last_plan()); cancel makes the next slice finish with reason "cancelled".
  void begin_plan(PlanRequest request);
  bool continue_plan(double slice_ms);
  void cancel_plan();
  bool planning() const { return run_ != nullptr; }
  PlanProgress plan_progress() const;
  const PlanReport& last_plan() const { return report_; }

 private:
  Database clips_;
  std::shared_ptr<const CharacterLibrary> character_;
  Scene scene_;
  bool has_scene_ = false;
  Task task_;
  SkillRegistry registry_;
  std::unique_ptr<PlanRun> run_;
  PlanReport report_;
};

}  // namespace modus
