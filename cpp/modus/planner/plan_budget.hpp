// How much a search may spend and how it reports while it runs: time, expansions, how many
// solutions to look for, cancellation and progress. Every limit is checked at every expansion,
// so it is honoured within a few milliseconds.
#pragma once

#include <functional>

namespace modus {

struct PlanProgress {
  long expansions = 0;
  long frontier = 0;
  double best_distance_m = 0.0;  // closest the search has come to the goal
  double elapsed_ms = 0.0;
  int solutions = 0;
};

struct PlanBudget {
  double time_limit_s = 10.0;
  long max_expansions = 500000;
  // Anytime: keep searching after the first solution, up to this many, while budget remains.
  int max_solutions = 1;
  std::function<bool()> cancelled;  // polled; true stops the search
  // Called about every progress_interval_ms with the state of the search.
  std::function<void(const PlanProgress&)> progress;
  double progress_interval_ms = 100.0;
};

}  // namespace modus
