#include "rrt_summary.hpp"

#include <algorithm>

#include "bench_support.hpp"

namespace modus_bench {
namespace {

// A failure counts as the whole budget.
double charged_ms(const RrtRun& run, double budget_ms) { return run.success ? run.ms : std::max(run.ms, budget_ms); }

}  // namespace

nlohmann::json summarize(const PlannerRuns& r, const std::vector<ReachCase>& cases, double budget_ms,
                         const CaseFilter& keep) {
  std::vector<double> ms_solved, ms_all, checks, length;
  int n = 0, solved = 0, timed_out = 0, verified = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    if (!keep(cases[i])) continue;
    const RrtRun& run = r.runs[i];
    n++;
    timed_out += run.timed_out;
    checks.push_back(static_cast<double>(run.checks));
    ms_all.push_back(charged_ms(run, budget_ms));
    if (!run.success) continue;
    solved++;
    verified += r.verified[i];
    ms_solved.push_back(run.ms);
    length.push_back(path_length(run.path));
  }
  return {{"problems", n},
          {"success_rate", n ? static_cast<double>(solved) / n : 0.0},
          {"paths_verified", verified},
          {"timed_out", timed_out},
          {"median_ms", median(ms_solved)},
          {"median_ms_failures_as_budget", median(ms_all)},
          {"median_checks", median(checks)},
          {"median_path_length_rad", median(length)}};
}

nlohmann::json compare(const PlannerRuns& ours, const PlannerRuns& theirs, const std::vector<ReachCase>& cases,
                       double budget_ms, const CaseFilter& keep) {
  int n = 0, ours_solved = 0, theirs_solved = 0;
  std::vector<double> ours_ms, theirs_ms, ratio;
  for (size_t i = 0; i < cases.size(); ++i) {
    if (!keep(cases[i])) continue;
    const RrtRun &a = ours.runs[i], &b = theirs.runs[i];
    n++;
    ours_solved += a.success && ours.verified[i];
    theirs_solved += b.success && theirs.verified[i];
    ours_ms.push_back(charged_ms(a, budget_ms));
    theirs_ms.push_back(charged_ms(b, budget_ms));
    if (a.success && b.success) ratio.push_back(a.ms / b.ms);
  }
  const double ours_median = median(ours_ms), theirs_median = median(theirs_ms);
  const double paired = median(ratio);
  return {{"problems", n},
          {"solved", {ours_solved, theirs_solved}},
          {"median_ms_failures_as_budget", {ours_median, theirs_median}},
          {"no_slower", n > 0 && ours_solved >= theirs_solved && ours_median <= theirs_median},
          {"both_solved", ratio.size()},
          {"median_time_ratio_both_solved", paired},
          {"no_slower_where_both_solve", ratio.empty() || paired <= 1.0}};
}

}  // namespace modus_bench
