// The door family (tests/problems/door_family): every problem planned once, natively, on
// several threads; per problem what it gave, and the solve rate by kind, as JSON on stdout.
// Arguments: repository root, problem count (60), time limit in seconds (10), threads (2), seed,
// and optionally a folder to write every problem's scene file to (to plan one with the CLI).
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>

#include "bench_support.hpp"
#include "door_family_run.hpp"

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : ".";
  const int count = argc > 2 ? std::atoi(argv[2]) : 60;
  const double limit = argc > 3 ? std::atof(argv[3]) : 10.0;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 2;
  const uint64_t seed = argc > 5 ? std::strtoull(argv[5], nullptr, 10) : 1;
  modus::PlanningSession session;
  modus_bench::add_default_clips(session, root);
  session.build_graph();
  const auto problems = modus::problems::door_family(count, seed);
  if (argc > 6)
    for (const auto& p : problems) std::ofstream(std::string(argv[6]) + "/" + p.name + ".json") << p.scene;
  modus::PlanBudget budget;
  budget.time_limit_s = limit;
  const auto outcomes = modus::problems::plan_door_family(session.character_library(), problems, budget, threads);
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, std::pair<int, int>> by_kind;
  std::vector<double> times;
  for (const auto& o : outcomes) {
    const auto& p = *o.problem;
    const nlohmann::json& s = o.summary;
    const bool ok = s["success"] == true && s["collisions"] == 0;
    times.push_back(s["plan_ms"].get<double>());
    for (const std::string& kind :
         {std::string(p.pull ? "pull" : "push"), std::string(p.hinge_right ? "hinge right" : "hinge left"),
          "width " + std::to_string(p.width).substr(0, 3), p.layout, std::string("all")}) {
      by_kind[kind].first += ok;
      by_kind[kind].second++;
    }
    rows.push_back({{"name", p.name},
                    {"layout", p.layout},
                    {"pull", p.pull},
                    {"hinge_right", p.hinge_right},
                    {"width", p.width},
                    {"handle_height", p.handle_height},
                    {"success", s["success"]},
                    {"plan_ms", s["plan_ms"]},
                    {"expansions", s["expansions"]},
                    {"modes", s["modes"]},
                    {"reason", s.value("reason", "")},
                    {"skill_stats", s["skill_stats"]},
                    {"widest_deg", o.widest_deg},
                    {"collisions", s["collisions"]},
                    {"self_collisions", s.value("self_collisions", 0)},
                    {"goal_error_m", s["goal_error_m"]},
                    {"hand_target_error_m", s.value("hand_target_error_m", 0.0)},
                    {"contact_frames", s.value("contact_frames", 0)},
                    {"doors", s.value("doors", nlohmann::json())}});
  }
  nlohmann::json kinds;
  for (const auto& [k, v] : by_kind) kinds[k] = {{"solved", v.first}, {"of", v.second}};
  std::cout << nlohmann::json{{"problems", rows}, {"by_kind", kinds}, {"median_ms", modus_bench::median(times)}}.dump(1)
            << "\n";
  return 0;
}
