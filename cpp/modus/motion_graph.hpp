// A feature-based motion graph: a node per foot landing, an edge per motion segment from one
// landing to the next. Edges leave a node either along its own clip or, through a
// transition, along the segment of a similar landing (same foot, pose distance under the
// threshold) elsewhere in the database.
#pragma once

#include <vector>

#include "modus/body_model.hpp"
#include "modus/database.hpp"
#include "modus/foot_plants.hpp"
#include "modus/segment_track.hpp"

namespace modus {

struct GraphParams {
  double transition_threshold_m = 0.06;  // maximum average joint distance of a transition
  int window_frames = 2;                 // pose distance compares frames f-w..f+w
  int blend_frames = 12;                 // frames over which a transition's pose offset fades out
  int sample_step = 3;                   // body samples every this many frames for collision tests
  PlantParams plants;
};

struct GraphNode {
  int clip;
  int frame;
  Side side;
};

struct Segment {
  int clip;
  int first_frame, last_frame;  // inclusive; first is a node's frame, last the next node's
  SegmentTrack track;
};

struct GraphEdge {
  int from, to;
  int segment;
  double transition_cost;  // 0 when the edge continues the node's own clip
  // Where the segment's first ground pose lies in the from-node's ground frame. Zero for a
  // clip's own continuation; for a transition, the small shift that puts the landing foot of
  // the new segment where the old one planted it, so that the foot does not slide.
  GroundPose entry;
  bool is_transition() const { return transition_cost > 0.0; }
};

struct GraphStats {
  int feature_count = 0;                                               // landings found before pruning
  int transition_candidates = 0;                                       // same-foot pairs compared
  int transitions_kept = 0;                                            // under the threshold, before pruning
  double transition_error_mean_m = 0.0, transition_error_max_m = 0.0;  // of kept transitions after pruning
};

struct MotionGraph {
  std::vector<GraphNode> nodes;
  std::vector<Segment> segments;
  std::vector<GraphEdge> edges;
  std::vector<std::vector<int>> out_edges;  // per node, indices into edges
  GraphStats stats;
  GraphParams params;
  FootJoints feet;
};

// Builds the graph and prunes it to its largest strongly connected component. Throws
// InputError when the database gives no such component (too little data, no landings).
MotionGraph build_motion_graph(const Database& db, const BodyModel& body, const GraphParams& params);

// Average joint distance between frame fa of clip a and frame fb of clip b after aligning
// their ground poses, over the window of frames around them.
double pose_distance(const Skeleton& skeleton, const Motion& a, int fa, const Motion& b, int fb, int window);

// Largest strongly connected component of a directed graph given by adjacency lists: the
// nodes in it, in increasing order.
std::vector<int> largest_strong_component(const std::vector<std::vector<int>>& adjacency);

}  // namespace modus
