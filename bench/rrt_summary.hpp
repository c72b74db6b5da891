// What the RRT comparison reports: one planner's runs over a subset of the problems (success
// rate, median time, checks, path length), and one planner against another on the same
// problems (whether it is no slower).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reach_problem_set.hpp"
#include "rrt_run.hpp"

namespace modus_bench {

struct PlannerRuns {
  std::string name;
  std::vector<RrtRun> runs;    // per problem
  std::vector<bool> verified;  // per problem: a success whose path passes path_solves
};

using CaseFilter = std::function<bool(const ReachCase&)>;

// Medians over the problems the filter keeps: of the time of the solved ones ("median_ms"),
// of the time of all with a failure counted as the whole budget, of the checks of all, and
// of the path length of the solved ones.
nlohmann::json summarize(const PlannerRuns& runs, const std::vector<ReachCase>& cases, double budget_ms,
                         const CaseFilter& keep);

// `ours` is no slower than `theirs` when it solves at least as many problems (verified paths)
// and its median time with failures counted as the budget is no longer. Beside it, the median
// of ours' time over theirs on the problems both solve (a subset that favours whichever
// planner solves fewer: the problems easiest for it).
nlohmann::json compare(const PlannerRuns& ours, const PlannerRuns& theirs, const std::vector<ReachCase>& cases,
                       double budget_ms, const CaseFilter& keep);

}  // namespace modus_bench
