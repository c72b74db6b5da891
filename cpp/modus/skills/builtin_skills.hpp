// The skills the core comes with, the paper's Sigma = {sigma_loc, sigma_reach, sigma_disp,
// sigma_release}, registered through the same registry as any skill of a user's.
#pragma once

#include "modus/skills/skill_registry.hpp"

namespace modus {

void register_builtin_skills(SkillRegistry& registry);
SkillRegistry builtin_skills();

}  // namespace modus
