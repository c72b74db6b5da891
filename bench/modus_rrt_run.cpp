#include "modus_rrt_run.hpp"

#include <chrono>

namespace modus_bench {
namespace {

struct BudgetSpent {};

}  // namespace

RrtRun run_modus_rrt(const modus::TimedRrtProblem& problem, uint64_t seed, double budget_s,
                     const modus::TimedRrtOptions& options) {
  using Clock = std::chrono::steady_clock;
  RrtRun run;
  const Clock::time_point t0 = Clock::now();
  const Clock::time_point deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget_s));
  modus::TimedRrtProblem p = problem;
  p.valid = [&problem, &run, deadline](const modus::RrtConfig& c, int frame) {
    if (Clock::now() > deadline) throw BudgetSpent{};
    run.checks++;
    return problem.valid(c, frame);
  };
  modus::Random rng(seed);
  try {
    modus::TimedRrtResult r = modus::plan_timed_rrt(p, rng, options);
    run.success = r.success;
    run.path = std::move(r.path);
  } catch (const BudgetSpent&) {
    run.timed_out = true;
  }
  run.ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return run;
}

}  // namespace modus_bench
