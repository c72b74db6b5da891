// Native benchmark: our time-parameterised RRT against OMPL's RRTConnect on the same arm reach
// problems (bench/reach_problem_set.hpp) with the same collision checker, the same time budget
// and the same seeds, as JSON on stdout. bench/run.mjs adds it to its report as "arm_rrt".
//
//   modus_bench_rrt [root=.] [problems per set=50] [budget s=1] [seed=1]
//
// Per planner and subset of problems: success rate, median time, collision checks, path length;
// then ours against RRTConnect ("comparisons") and the target ("target.met").
#include <cstdlib>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "bench_support.hpp"
#include "modus/io/scene_json.hpp"
#include "modus_rrt_run.hpp"
#include "ompl_direction_probe.hpp"
#include "ompl_rrt_connect.hpp"
#include "reach_problem_set.hpp"
#include "rrt_summary.hpp"

namespace {

using modus_bench::RrtRun;

nlohmann::json rejected_json(const modus_bench::ReachSetStats& s) {
  return {{"drawn", s.drawn},
          {"ik_failed", s.ik_failed},
          {"too_fast", s.too_fast},
          {"ends_in_collision", s.ends_invalid},
          {"no_blocking_box", s.box_not_found}};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : ".";
  const int per_set = argc > 2 ? std::max(1, std::atoi(argv[2])) : 50;
  const double budget_s = argc > 3 ? std::max(0.001, std::atof(argv[3])) : 1.0;
  const uint64_t seed = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 1;
  modus_bench::init_ompl(static_cast<uint32_t>(seed));

  modus::PlanningSession session;
  modus_bench::add_default_clips(session, root);
  session.build_graph();
  const std::string scene_path = root + "/assets/scenes/door.json";
  const modus::Scene scene =
      modus::read_scene_file(modus_bench::read_text(scene_path), scene_path, session.skills().names()).scene;
  modus::WorldStates worlds(scene);
  const modus::SkillParams params;
  modus::Random skill_rng(seed ^ 0x5eedULL);
  modus::ManipulationContext ctx(modus::SkillContext{session.character(), scene, worlds, params, skill_rng});
  const modus::MotionGraph& graph = session.character().graph();

  modus_bench::ReachSetStats open_stats, blocked_stats;
  std::vector<modus_bench::ReachCase> cases =
      modus_bench::make_reach_cases(ctx, graph, per_set, false, seed, open_stats);
  for (auto& c : modus_bench::make_reach_cases(ctx, graph, per_set, true, seed + 1000003, blocked_stats))
    cases.push_back(std::move(c));

  // The planners. Ours searches (try_direct off); the budget alone stops it, unless capped at
  // the reach skill's 1500 iterations. RRTConnect with time in frames (as the problem states
  // it), and with time scaled by max_step so that a frame weighs as much as the arm may turn
  // in it (OMPL's metric is Euclidean; in frames, time swamps the arm's coordinates).
  modus::TimedRrtOptions searching;
  searching.try_direct = false;
  searching.max_iterations = 1 << 30;
  modus::TimedRrtOptions no_shortcuts = searching;
  no_shortcuts.shortcut_rounds = 0;
  modus::TimedRrtOptions skill_cap;
  skill_cap.try_direct = false;
  using Planner = std::function<RrtRun(const modus::TimedRrtProblem&, uint64_t)>;
  auto ours = [budget_s](const modus::TimedRrtOptions& o) -> Planner {
    return [budget_s, o](const modus::TimedRrtProblem& p, uint64_t s) {
      return modus_bench::run_modus_rrt(p, s, budget_s, o);
    };
  };
  auto ompl = [budget_s](bool scaled) -> Planner {
    return [budget_s, scaled](const modus::TimedRrtProblem& p, uint64_t s) {
      return modus_bench::run_ompl_rrt_connect(p, static_cast<uint32_t>(s), budget_s, scaled ? p.max_step : 1.0);
    };
  };
  const std::vector<std::pair<std::string, Planner>> planners = {
      {"modus_timed_rrt", ours(searching)},
      {"modus_timed_rrt_no_shortcuts", ours(no_shortcuts)},
      {"modus_timed_rrt_1500_iterations", ours(skill_cap)},
      {"ompl_rrtconnect", ompl(false)},
      {"ompl_rrtconnect_time_scaled", ompl(true)},
  };
  std::vector<modus_bench::PlannerRuns> results(planners.size());
  for (size_t k = 0; k < planners.size(); ++k) {
    results[k].name = planners[k].first;
    results[k].runs.resize(cases.size());
    results[k].verified.resize(cases.size());
  }
  for (size_t i = 0; i < cases.size(); ++i) {
    const modus::TimedRrtProblem& p = cases[i].problem.rrt;
    // Each problem with the same seed for every planner; who goes first rotates (warm caches).
    for (size_t j = 0; j < planners.size(); ++j) {
      const size_t k = (i + j) % planners.size();
      results[k].runs[i] = planners[k].second(p, seed + i);
      results[k].verified[i] = results[k].runs[i].success && modus_bench::path_solves(p, results[k].runs[i].path);
    }
  }

  const double budget_ms = 1000.0 * budget_s;
  const std::vector<std::pair<std::string, modus_bench::CaseFilter>> subsets = {
      {"all", [](const modus_bench::ReachCase&) { return true; }},
      {"open", [](const modus_bench::ReachCase& c) { return !c.blocked; }},
      {"blocked", [](const modus_bench::ReachCase& c) { return c.blocked; }},
      {"standing", [](const modus_bench::ReachCase& c) { return c.base_kind == "hold"; }},
      {"walking", [](const modus_bench::ReachCase& c) { return c.base_kind == "step"; }},
  };
  nlohmann::json reports;
  for (const auto& r : results)
    for (const auto& [name, keep] : subsets) reports[r.name][name] = modus_bench::summarize(r, cases, budget_ms, keep);

  // The target: our search no slower than RRTConnect's (both configurations), over all the
  // problems and over the blocked ones. With shortcuts ours also smooths its path, which
  // RRTConnect does not: reported beside, not judged.
  nlohmann::json comparisons;
  bool met = true;
  for (size_t a : {1, 0})
    for (size_t b : {3, 4})
      for (size_t s : {0, 2}) {
        const nlohmann::json c = modus_bench::compare(results[a], results[b], cases, budget_ms, subsets[s].second);
        comparisons[results[a].name + " vs " + results[b].name][subsets[s].first] = c;
        if (a == 1) met = met && c["no_slower"].get<bool>();
      }

  int direct_open = 0, n_open = 0, frames_min = 1 << 30, frames_max = 0;
  for (const auto& c : cases) {
    if (!c.blocked) n_open++, direct_open += c.direct_free;
    frames_min = std::min(frames_min, c.frames);
    frames_max = std::max(frames_max, c.frames);
  }
  const modus_bench::DirectionProbe probe = modus_bench::probe_rrt_connect_direction();
  const nlohmann::json out = {
      {"platform", "native"},
      {"ompl_version", MODUS_OMPL_VERSION},
      {"time_budget_s", budget_s},
      {"seed", seed},
      {"problems",
       {{"open", n_open},
        {"blocked", static_cast<int>(cases.size()) - n_open},
        {"frames_min", frames_min},
        {"frames_max", frames_max},
        {"rejected_open", rejected_json(open_stats)},
        {"rejected_blocked", rejected_json(blocked_stats)}}},
      {"direct_path_suffices",
       {{"open", n_open ? static_cast<double>(direct_open) / n_open : 0.0},
        {"blocked", 0.0},
        {"all", cases.empty() ? 0.0 : static_cast<double>(direct_open) / cases.size()}}},
      {"ompl_check_order",
       {{"start_tree_node_first", probe.start_tree_node_first},
        {"start_tree_node_second", probe.start_tree_node_second},
        {"goal_tree_node_first", probe.goal_tree_node_first},
        {"goal_tree_node_second", probe.goal_tree_node_second},
        {"both_trees_in_path_order", probe.path_order()}}},
      {"planners", reports},
      {"comparisons", comparisons},
      {"target",
       {{"rule",
         "modus_timed_rrt_no_shortcuts no slower than ompl_rrtconnect and ompl_rrtconnect_time_scaled, on all "
         "problems and on the blocked ones: at least as many verified solutions, and median time with failures "
         "counted as the budget no longer"},
        {"met", met && probe.path_order()}}}};
  std::cout << out.dump() << "\n";
  return 0;
}
