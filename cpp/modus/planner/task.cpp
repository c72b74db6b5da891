#include "modus/planner/task.hpp"

#include <algorithm>

namespace modus {

int Task::mode_index(const std::string& name) const {
  for (size_t i = 0; i < modes.size(); ++i)
    if (modes[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<int> Task::activated(int mode) const {
  std::vector<int> out;
  for (size_t s = 0; s < skills.size(); ++s) {
    const TaskSkill& k = skills[s];
    const bool from = std::find(k.from_modes.begin(), k.from_modes.end(), mode) != k.from_modes.end();
    const bool allowed = std::find(next[mode].begin(), next[mode].end(), k.to_mode) != next[mode].end();
    if (from && allowed) out.push_back(static_cast<int>(s));
  }
  return out;
}

}  // namespace modus
