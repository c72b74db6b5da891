#include "modus/io/task_json.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "modus/core/input_error.hpp"

namespace modus {

Task parse_task_json(const std::string& text, const std::string& source, const std::vector<std::string>& skills) {
  using nlohmann::json;
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(source, 0, std::string("invalid JSON: ") + e.what());
  }
  if (!root.is_object() || !root.contains("task")) return locomotion_task();
  const json& t = root["task"];
  auto fail = [&](const std::string& field, const std::string& what) -> void {
    throw InputError(source, 0, "field 'task." + field + "' " + what);
  };
  auto text_of = [&](const json& v, const std::string& field) {
    if (!v.is_string()) fail(field, "must be a string");
    return v.get<std::string>();
  };
  if (!t.is_object()) fail("", "must be an object");
  Task task;
  if (!t.contains("modes") || !t["modes"].is_array() || t["modes"].empty()) fail("modes", "must be a non-empty array");
  for (size_t i = 0; i < t["modes"].size(); ++i) {
    const std::string m = text_of(t["modes"][i], "modes[" + std::to_string(i) + "]");
    if (task.mode_index(m) >= 0) fail("modes[" + std::to_string(i) + "]", "repeats mode '" + m + "'");
    task.modes.push_back(m);
  }
  auto mode = [&](const json& v, const std::string& field) {
    const int m = task.mode_index(text_of(v, field));
    if (m < 0) fail(field, "names a mode not in 'task.modes'");
    return m;
  };
  task.start_mode = t.contains("start_mode") ? mode(t["start_mode"], "start_mode") : 0;
  task.goal_mode = t.contains("goal_mode") ? mode(t["goal_mode"], "goal_mode") : task.start_mode;
  task.next.assign(task.modes.size(), {});
  if (!t.contains("next") || !t["next"].is_object()) fail("next", "must be an object: mode -> modes that may follow");
  for (const auto& [from, list] : t["next"].items()) {
    const int m = task.mode_index(from);
    if (m < 0) fail("next." + from, "is not a mode in 'task.modes'");
    if (!list.is_array()) fail("next." + from, "must be an array of modes");
    for (size_t i = 0; i < list.size(); ++i)
      task.next[m].push_back(mode(list[i], "next." + from + "[" + std::to_string(i) + "]"));
  }
  if (!t.contains("skills") || !t["skills"].is_array() || t["skills"].empty())
    fail("skills", "must be a non-empty array");
  for (size_t i = 0; i < t["skills"].size(); ++i) {
    const std::string path = "skills[" + std::to_string(i) + "]";
    const json& k = t["skills"][i];
    if (!k.is_object() || !k.contains("skill") || !k.contains("from") || !k.contains("to"))
      fail(path, "needs 'skill', 'from' (modes) and 'to' (a mode)");
    TaskSkill s;
    s.skill = text_of(k["skill"], path + ".skill");
    if (std::find(skills.begin(), skills.end(), s.skill) == skills.end()) {
      std::string known;
      for (const std::string& n : skills) known += (known.empty() ? "" : ", ") + n;
      fail(path + ".skill", "'" + s.skill + "' is not a skill of this build (" + known + ")");
    }
    if (!k["from"].is_array()) fail(path + ".from", "must be an array of modes");
    for (size_t j = 0; j < k["from"].size(); ++j)
      s.from_modes.push_back(mode(k["from"][j], path + ".from[" + std::to_string(j) + "]"));
    s.to_mode = mode(k["to"], path + ".to");
    task.skills.push_back(s);
  }
  return task;
}

}  // namespace modus
