// JSON summaries of a character library and of a plan's report: the CLI prints them and the
// WebAssembly module returns them, so both front ends say exactly the same thing.
#pragma once

#include <nlohmann/json.hpp>

#include "modus/character/character_library.hpp"
#include "modus/quality/plan_report.hpp"

namespace modus {

nlohmann::json graph_summary_json(const CharacterLibrary& character);
nlohmann::json plan_summary_json(const PlanReport& report);
// The whole plan: the summary, the skeleton, every frame (root, local rotations, mode, hand
// contact) and the objects' tracks (door angles per frame).
nlohmann::json plan_json(const PlanReport& report, const Skeleton& skeleton);
// The search tree of a plan (paper Figure 3): every partial motion's ground projections at
// both ends (the root for locomotion), and the chosen branch.
nlohmann::json search_tree_json(const PlanReport& report);
// Rounds for output: summaries compare across platforms at this precision.
double round_to(double value, int decimals);

}  // namespace modus
