// The motion graph as a versioned binary file, so that a database's graph is built once:
// the structure (nodes, segments, deformation angles, edges and their transition data) and
// a fingerprint of the database it was built from. Tracks are recomputed on load (cheap).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "modus/graph/motion_graph.hpp"

namespace modus {

constexpr uint32_t kGraphFileVersion = 1;

// Hash of every clip's frames (names excluded): a graph file only fits the same motion data.
uint64_t database_fingerprint(const Database& db);

std::vector<uint8_t> save_graph(const MotionGraph& graph, const Database& db);

// Throws InputError naming `source` when the bytes are not a graph file of this version or
// were built from other motion data.
MotionGraph load_graph(const std::vector<uint8_t>& bytes, const std::string& source, const Database& db,
                       const BodyModel& body);

}  // namespace modus
