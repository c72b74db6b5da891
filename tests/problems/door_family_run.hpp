// Plans a family of door problems on one shared character library, several at a time (one
// plan run per thread, the library shared read-only), and gathers what each gave.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "door_family.hpp"
#include "modus/character/character_library.hpp"
#include "modus/planner/plan_budget.hpp"

namespace modus::problems {

struct DoorOutcome {
  const DoorProblem* problem;
  nlohmann::json summary;          // plan_summary_json of the report
  double wall_ms = 0.0;            // the plan run, set-up to report
  std::vector<double> widest_deg;  // per door: the widest any world state of the search opened it
};

std::vector<DoorOutcome> plan_door_family(const std::shared_ptr<const CharacterLibrary>& character,
                                          const std::vector<DoorProblem>& problems, const PlanBudget& budget,
                                          int threads, uint64_t seed = 1);

}  // namespace modus::problems
