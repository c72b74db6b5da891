// Sigma as a registry: skills by name, each made fresh for one plan run from what the run
// gives it. The built-in skills register here like any user skill (builtin_skills.hpp); the
// names a task may use are the registry's.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "modus/character/character_library.hpp"
#include "modus/core/random.hpp"
#include "modus/planner/skill.hpp"
#include "modus/skills/skill_params.hpp"
#include "modus/world/scene.hpp"
#include "modus/world/world_state.hpp"

namespace modus {

// What one plan run gives its skills; everything outlives the skills made from it.
struct SkillContext {
  const CharacterLibrary& character;
  const Scene& scene;
  WorldStates& worlds;  // the run's states of the movable objects
  const SkillParams& params;
  Random& rng;  // the run's stream for the skills' own sampling (the arm RRTs): seeded, shared in call order
};

using SkillFactory = std::function<std::unique_ptr<Skill>(const SkillContext&)>;

class SkillRegistry {
 public:
  // Registers a skill under a name; a name already there is replaced.
  void add(const std::string& name, SkillFactory make);
  bool has(const std::string& name) const;
  std::vector<std::string> names() const;
  // A new skill of that name for one plan run; std::invalid_argument for a name not registered.
  std::unique_ptr<Skill> make(const std::string& name, const SkillContext& context) const;

 private:
  std::vector<std::pair<std::string, SkillFactory>> entries_;
};

}  // namespace modus
