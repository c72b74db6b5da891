// The "task" of a scene file: modes, tau ("next") and lambda ("skills": from which modes each
// skill acts and the mode it leads to). A scene without one is locomotion only.
#pragma once

#include <string>
#include <vector>

#include "modus/planner/task.hpp"

namespace modus {

// Reads the task of scene JSON text; `skills` are the skill names this build offers.
// Errors are InputErrors naming the field.
Task parse_task_json(const std::string& scene_text, const std::string& source, const std::vector<std::string>& skills);

}  // namespace modus
