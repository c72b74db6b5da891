#include "door_family_run.hpp"

#include <atomic>
#include <chrono>
#include <limits>
#include <thread>

#include "modus/io/report_json.hpp"
#include "modus/io/scene_json.hpp"
#include "modus/session/plan_run.hpp"
#include "modus/skills/builtin_skills.hpp"

namespace modus_bench {

std::vector<DoorOutcome> plan_door_family(const std::shared_ptr<const modus::CharacterLibrary>& character,
                                          const std::vector<modus::problems::DoorProblem>& problems,
                                          double time_limit_s, int threads, uint64_t seed) {
  const modus::SkillRegistry registry = modus::builtin_skills();
  std::vector<DoorOutcome> out(problems.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < problems.size(); i = next++) {
      const modus::problems::DoorProblem& p = problems[i];
      const auto t0 = std::chrono::steady_clock::now();
      const modus::SceneFile file = modus::read_scene_file(p.scene, p.name, registry.names());
      modus::PlanRequest request;
      request.query = file.query;
      request.seed = seed;
      request.budget.time_limit_s = time_limit_s;
      modus::PlanRun run(character, file.scene, *file.task, registry, request);
      run.run(std::numeric_limits<double>::infinity());
      out[i].problem = &p;
      out[i].summary = modus::plan_summary_json(run.report());
      out[i].widest_deg.assign(file.scene.doors.size(), 0.0);
      for (int w = 0; w < run.worlds().size(); ++w)
        for (size_t d = 0; d < file.scene.doors.size(); ++d)
          out[i].widest_deg[d] = std::max(out[i].widest_deg[d], modus::rad_to_deg(run.worlds()[w].door_angles[d]));
      out[i].wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return out;
}

}  // namespace modus_bench
