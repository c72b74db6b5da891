#include "door_family_run.hpp"

#include <atomic>
#include <chrono>
#include <limits>
#include <thread>

#include "modus/io/report_json.hpp"
#include "modus/io/scene_json.hpp"
#include "modus/session/plan_run.hpp"
#include "modus/skills/builtin_skills.hpp"

namespace modus::problems {

std::vector<DoorOutcome> plan_door_family(const std::shared_ptr<const CharacterLibrary>& character,
                                          const std::vector<DoorProblem>& problems, const PlanBudget& budget,
                                          int threads, uint64_t seed) {
  const SkillRegistry registry = builtin_skills();
  std::vector<DoorOutcome> out(problems.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < problems.size(); i = next++) {
      const DoorProblem& p = problems[i];
      const auto t0 = std::chrono::steady_clock::now();
      const SceneFile file = read_scene_file(p.scene, p.name, registry.names());
      PlanRequest request;
      request.query = file.query;
      request.seed = seed;
      request.budget = budget;
      PlanRun run(character, file.scene, *file.task, registry, request);
      run.run(std::numeric_limits<double>::infinity());
      out[i].problem = &p;
      out[i].summary = plan_summary_json(run.report());
      out[i].widest_deg.assign(file.scene.doors.size(), 0.0);
      for (int w = 0; w < run.worlds().size(); ++w)
        for (size_t d = 0; d < file.scene.doors.size(); ++d)
          out[i].widest_deg[d] = std::max(out[i].widest_deg[d], rad_to_deg(run.worlds()[w].door_angles[d]));
      out[i].wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return out;
}

}  // namespace modus::problems
