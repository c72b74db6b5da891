// Native benchmark: graph build and plan times for the default database, as JSON on stdout.
// bench/run.mjs runs it beside the WebAssembly build of the same code.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench_support.hpp"
#include "modus/io/scene_json.hpp"
#include "modus/session/planning_session.hpp"
#include "modus/skills/locomotion_skill.hpp"

using modus_bench::median;
using modus_bench::read_text;

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : ".";
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 10;
  modus::PlanningSession session;
  modus_bench::add_default_clips(session, root);
  std::vector<double> build;
  for (int i = 0; i < runs; ++i) build.push_back(session.build_graph());
  nlohmann::json out = {{"platform", "native"},
                        {"runs", runs},
                        {"graph_build_ms", median(build)},
                        {"nodes", session.character().graph().nodes.size()}};
  // Plan times over seeds 1..runs: the search alone (plan_ms) and with synthesis and checks.
  auto measure = [&](const char* name, bool deformations, int cull_max) {
    const std::string path = root + "/assets/scenes/" + name + ".json";
    const std::string text = read_text(path);
    const modus::SceneFile file = modus::read_scene_file(text, path, session.skills().names());
    session.set_scene(file.scene);
    session.set_task(file.task.value_or(modus::locomotion_task()));
    std::vector<double> times, search, expansions;
    int solved = 0;
    {  // one untimed plan first, as bench/run.mjs does for WebAssembly (caches warm alike)
      modus::PlanRequest r;
      r.query = file.query;
      r.seed = static_cast<uint64_t>(runs + 1);
      session.plan(r);
    }
    for (int seed = 1; seed <= runs; ++seed) {
      modus::PlanRequest r;
      r.query = file.query;
      r.seed = static_cast<uint64_t>(seed);
      r.skills.locomotion.use_deformations = deformations;
      r.search.cull_max_nodes = cull_max;
      r.budget.time_limit_s = 60.0;
      const auto t0 = std::chrono::steady_clock::now();
      const modus::PlanReport& o = session.plan(r);
      times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      solved += o.result.success && o.collisions.frames_in_collision == 0;
      search.push_back(o.result.plan_ms);
      expansions.push_back(static_cast<double>(o.result.expansions));
    }
    return nlohmann::json{{"plan_ms", median(search)},
                          {"plan_total_ms", median(times)},
                          {"expansions", median(expansions)},
                          {"success_rate", static_cast<double>(solved) / runs}};
  };
  const int cull_default = modus::SearchParams{}.cull_max_nodes;
  for (const char* name : {"corridor", "obstacles", "narrow", "door", "door_obstacles"}) {
    const nlohmann::json m = measure(name, true, cull_default);
    out["plan_ms"][name] = m["plan_ms"];
    out["plan_total_ms"][name] = m["plan_total_ms"];
    out["success_rate"][name] = m["success_rate"];
  }
  // Ablation: deformations and grid culling on and off (paper 3.1 and 4.1).
  for (const char* name : {"narrow", "tight", "obstacles"})
    for (bool deformations : {true, false})
      for (int cull : {cull_default, 0}) {
        nlohmann::json m = measure(name, deformations, cull);
        m["scene"] = name;
        m["deformations"] = deformations;
        m["culling"] = cull > 0;
        out["ablation"].push_back(m);
      }
  std::cout << out.dump() << "\n";
  return 0;
}
