#include "modus/io/task_json.hpp"

#include <algorithm>

namespace modus {

std::optional<Task> read_task(const JsonFields& scene, const std::vector<std::string>& skills) {
  using nlohmann::json;
  if (!scene.has("task")) return std::nullopt;
  const JsonFields t = scene.object("task");
  auto fail = [&](const std::string& field, const std::string& what) { t.fail("task." + field, what); };
  Task task;
  if (!t.has("modes") || !t.get("modes").is_array() || t.get("modes").empty())
    fail("modes", "must be a non-empty array");
  const json& modes = t.get("modes");
  for (size_t i = 0; i < modes.size(); ++i) {
    const std::string field = "task.modes[" + std::to_string(i) + "]";
    const std::string m = t.text_of(modes[i], field);
    if (task.mode_index(m) >= 0) t.fail(field, "repeats mode '" + m + "'");
    task.modes.push_back(m);
  }
  auto mode = [&](const json& v, const std::string& field) {
    const int m = task.mode_index(t.text_of(v, "task." + field));
    if (m < 0) fail(field, "names a mode not in 'task.modes'");
    return m;
  };
  task.start_mode = t.has("start_mode") ? mode(t.get("start_mode"), "start_mode") : 0;
  task.goal_mode = t.has("goal_mode") ? mode(t.get("goal_mode"), "goal_mode") : task.start_mode;
  task.next.assign(task.modes.size(), {});
  if (!t.has("next") || !t.get("next").is_object()) fail("next", "must be an object: mode -> modes that may follow");
  for (const auto& [from, list] : t.get("next").items()) {
    const int m = task.mode_index(from);
    if (m < 0) fail("next." + from, "is not a mode in 'task.modes'");
    if (!list.is_array()) fail("next." + from, "must be an array of modes");
    for (size_t i = 0; i < list.size(); ++i)
      task.next[m].push_back(mode(list[i], "next." + from + "[" + std::to_string(i) + "]"));
  }
  if (!t.has("skills") || !t.get("skills").is_array() || t.get("skills").empty())
    fail("skills", "must be a non-empty array");
  const json& list = t.get("skills");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = "skills[" + std::to_string(i) + "]";
    const json& k = list[i];
    if (!k.is_object() || !k.contains("skill") || !k.contains("from") || !k.contains("to"))
      fail(path, "needs 'skill', 'from' (modes) and 'to' (a mode)");
    TaskSkill s;
    s.skill = t.text_of(k["skill"], "task." + path + ".skill");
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
