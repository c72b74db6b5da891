// JSON summaries of a session's graph and plan: the CLI prints them and the WebAssembly
// module returns them, so both front ends say exactly the same thing.
#pragma once

#include <nlohmann/json.hpp>

#include "modus/session/planning_session.hpp"

namespace modus {

nlohmann::json graph_summary_json(const PlanningSession& session);
nlohmann::json plan_summary_json(const PlanningSession& session);
// The whole last plan: the summary, the skeleton, every frame (root, local rotations, mode,
// hand contact) and the objects' tracks (door angles per frame).
nlohmann::json plan_json(const PlanningSession& session);
// The search tree of the last plan (paper Figure 3): every partial motion's ground
// projections at both ends (the root for locomotion), and the chosen branch.
nlohmann::json search_tree_json(const PlanningSession& session);
// Rounds for output: summaries compare across platforms at this precision.
double round_to(double value, int decimals);

}  // namespace modus
