// The "task" of a scene file: modes, tau ("next") and lambda ("skills": from which modes each
// skill acts and the mode it leads to).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "modus/io/json_document.hpp"
#include "modus/planner/task.hpp"

namespace modus {

// The task of a scene file's top-level object, none when it has no "task". `skills` are the
// names a task may use (the skill registry's). Errors are InputErrors naming the line and field.
std::optional<Task> read_task(const JsonFields& scene, const std::vector<std::string>& skills);

}  // namespace modus
