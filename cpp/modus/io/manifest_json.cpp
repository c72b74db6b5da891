#include "modus/io/manifest_json.hpp"

#include <nlohmann/json.hpp>

#include "modus/core/input_error.hpp"

namespace modus {

Manifest parse_manifest_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, 0, std::string("invalid JSON: ") + e.what());
  }
  auto field = [&](const nlohmann::json& o, const char* key, const std::string& path) -> const nlohmann::json& {
    if (!o.is_object() || !o.contains(key)) throw InputError(source, 0, "field '" + path + key + "' is missing");
    return o[key];
  };
  Manifest m;
  try {
    m.database = j.value("database", "");
    m.data_dir = j.value("data_dir", "");
    m.unit_m = j.value("unit_m", 0.0);
    const auto& clips = field(j, "clips", "");
    if (!clips.is_array() || clips.empty()) throw InputError(source, 0, "field 'clips' must be a non-empty array");
    for (size_t i = 0; i < clips.size(); ++i) {
      const std::string path = "clips[" + std::to_string(i) + "].";
      ManifestClip c;
      c.file = field(clips[i], "file", path).get<std::string>();
      c.label = clips[i].value("label", c.file);
      c.first_frame = clips[i].value("first_frame", -1);
      c.last_frame = clips[i].value("last_frame", -1);
      m.clips.push_back(c);
    }
  } catch (const nlohmann::json::type_error& e) {
    throw InputError(source, 0, std::string("a field has the wrong type: ") + e.what());
  }
  return m;
}

}  // namespace modus
