// Scene files (JSON, format in README.md) to Scene. Errors name the file and the field.
#pragma once

#include <string>

#include "modus/world/scene.hpp"

namespace modus {

Scene parse_scene_json(const std::string& text, const std::string& source);

}  // namespace modus
