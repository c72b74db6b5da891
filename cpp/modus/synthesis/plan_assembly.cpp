#include "modus/synthesis/plan_assembly.hpp"

#include "modus/synthesis/foot_lock.hpp"
#include "modus/synthesis/motion_synthesis.hpp"

namespace modus {

AssembledPlan assemble(const CharacterLibrary& character, const PlanResult& plan,
                       const std::vector<const Skill*>& skills, const Task& task, int doors) {
  AssembledPlan out;
  if (!plan.success) return out;
  SynthesizedMotion synthesized = synthesize_plan(character.database(), character.graph(), plan);
  lock_feet(character.skeleton(), character.foot_slide_meter(), synthesized.motion);
  // Layers (arm motions on top of walking, the doors they move) go on after the feet are locked.
  out.layered.motion = std::move(synthesized.motion);
  out.layered.reset_layers(doors);
  out.frame_modes.assign(out.layered.motion.frames(), task.start_mode);
  for (size_t s = 0; s < plan.steps.size(); ++s) {
    int first = 0, last = -1;
    if (!layer_range(synthesized, plan, static_cast<int>(s), first, last)) continue;
    for (int f = first; f <= last; ++f) out.frame_modes[f] = plan.steps[s].mode;
    skills[plan.steps[s].skill]->superimpose(plan.steps[s], out.layered, first, last);
  }
  out.step_of_frame = std::move(synthesized.step_of_frame);
  return out;
}

}  // namespace modus
