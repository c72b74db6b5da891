#include "modus/skills/builtin_skills.hpp"

#include "modus/skills/displacement_skill.hpp"
#include "modus/skills/locomotion_skill.hpp"
#include "modus/skills/reach_skill.hpp"
#include "modus/skills/release_skill.hpp"

namespace modus {

void register_builtin_skills(SkillRegistry& registry) {
  register_locomotion_skill(registry);
  register_reach_skill(registry);
  register_displacement_skill(registry);
  register_release_skill(registry);
}

SkillRegistry builtin_skills() {
  SkillRegistry r;
  register_builtin_skills(r);
  return r;
}

}  // namespace modus
