// What the native benchmarks share: reading a file, medians, and the default motion database
// (assets/mocap/cmu69.json, its clips in data/) loaded into a planning session.
#pragma once

#include <string>
#include <vector>

#include "modus/session/planning_session.hpp"

namespace modus_bench {

std::string read_text(const std::string& path);

// The median; NaN for no values (JSON null).
double median(std::vector<double> values);

// Adds the clips of the default database, found under the repository root, to the session.
void add_default_clips(modus::PlanningSession& session, const std::string& root);

}  // namespace modus_bench
