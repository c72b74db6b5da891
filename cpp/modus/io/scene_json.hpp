// Scene files (JSON, format in README.md): the environment (boxes, walls, doors, bounds) and
// the file's default query (start and goal) and task. Errors name the file, the line and the field.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "modus/planner/plan_query.hpp"
#include "modus/planner/task.hpp"
#include "modus/world/scene.hpp"

namespace modus {

struct SceneFile {
  Scene scene;
  PlanQuery query;           // the file's start (its graph node left to the seed) and goal
  std::optional<Task> task;  // none in the file: locomotion only
  std::string description;
};

// `skills`: the names a task may use (the skill registry's).
SceneFile read_scene_file(const std::string& text, const std::string& source, const std::vector<std::string>& skills);

}  // namespace modus
