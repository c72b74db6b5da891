// Pictures of a motion graph, as SVG text: the deformation fan of a walk (paper Figure 5),
// heel and toe drift of deformed steps (Figure 4), and the graph itself.
#pragma once

#include <string>

#include "modus/graph/motion_graph.hpp"
#include "modus/motion/database.hpp"

namespace modus {

struct GraphPlots {
  std::string deformation_fan;  // ground root paths, original and deformed from -1 to 1 degrees
  std::string foot_drift;       // heel and toe ground projections, original and deformed by 0.5 and 1 degree
  std::string graph;            // nodes on clip timelines, transitions as arcs
};

GraphPlots make_graph_plots(const Database& db, const MotionGraph& graph);

}  // namespace modus
