// Modes Theta, the transition function tau and the activation function lambda of a planning
// problem, as data: each mode lists the modes that may follow it; each skill lists the modes
// it may be activated from and the mode it leads to.
#pragma once

#include <string>
#include <vector>

namespace modus {

struct TaskSkill {
  std::string skill;            // a name of the planner's skill set
  std::vector<int> from_modes;  // lambda: the modes it is activated from
  int to_mode = 0;              // the mode its partial motion leads to
};

struct Task {
  std::vector<std::string> modes;
  std::vector<std::vector<int>> next;  // tau: per mode, the modes allowed to follow
  std::vector<TaskSkill> skills;
  int start_mode = 0, goal_mode = 0;

  int mode_index(const std::string& name) const;
  // lambda(mode): the task's skills activated from it whose target tau allows.
  std::vector<int> activated(int mode) const;
};

}  // namespace modus
