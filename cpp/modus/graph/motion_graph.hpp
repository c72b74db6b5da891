// A feature-based motion graph: a node per foot landing, an edge per motion segment from one
// landing to the next. Edges leave a node either along its own clip or, through a
// transition, along the segment of a similar landing (same foot, pose distance under the
// threshold) elsewhere in the database.
#pragma once

#include <cstdint>
#include <vector>

#include "modus/body/body_model.hpp"
#include "modus/graph/segment_track.hpp"
#include "modus/motion/database.hpp"
#include "modus/motion/foot_plants.hpp"

namespace modus {

struct GraphParams {
  double transition_threshold_m = 0.06;  // maximum average joint distance of a transition
  int window_frames = 2;                 // pose distance compares frames f-w..f+w
  int blend_frames = 12;                 // frames over which a transition's pose offset fades out
  int sample_step = 3;                   // body samples every this many frames for collision tests
  // Deformations of every segment (paper §3.1), degrees; one is kept when its foot-slide
  // quality (deformation_quality) stays under the threshold.
  std::vector<double> deformation_angles_deg = {-0.2, -0.1, 0.1, 0.2};
  double deformation_quality_max_m2 = 4e-4;  // conservative: 2 cm RMS drift of heels and toes
  PlantParams plants;
};

struct GraphNode {
  int clip;
  int frame;
  Side side;
};

struct SegmentDeformation {
  double angle_deg;
  double quality_m2;  // deformation_quality against the original frames
  SegmentTrack track;
};

struct Segment {
  int clip;
  int first_frame, last_frame;                   // inclusive; first is a node's frame, last the next node's
  SegmentTrack track;                            // the original frames
  std::vector<SegmentDeformation> deformations;  // the kept ones

  int variants() const { return 1 + static_cast<int>(deformations.size()); }
  // Variant 0 is the original, k > 0 the deformation k - 1.
  const SegmentTrack& variant_track(int k) const { return k == 0 ? track : deformations[k - 1].track; }
  double variant_angle_deg(int k) const { return k == 0 ? 0.0 : deformations[k - 1].angle_deg; }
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
  int deformations_kept = 0, deformations_rejected = 0;
  double deformation_quality_mean_m2 = 0.0;  // of the kept deformations
};

struct MotionGraph {
  std::vector<GraphNode> nodes;
  std::vector<Segment> segments;
  std::vector<GraphEdge> edges;
  std::vector<std::vector<int>> out_edges;  // per node, indices into edges
  GraphStats stats;
  GraphParams params;
  FootJoints feet;
  double fps = 60.0;  // of the database's clips
};

// Builds the graph, its features the landings of `feet`, and prunes it to its largest strongly
// connected component. Throws InputError when the database gives no such component (too
// little data, no landings).
MotionGraph build_motion_graph(const Database& db, const BodyModel& body, const FootJoints& feet,
                               const GraphParams& params);

// The start node (the phase of the gait) a seed picks.
int start_node_for_seed(const MotionGraph& graph, uint64_t seed);

// Average joint distance between frame fa of clip a and frame fb of clip b after aligning
// their ground poses, over the window of frames around them.
double pose_distance(const Skeleton& skeleton, const Motion& a, int fa, const Motion& b, int fb, int window);

// Largest strongly connected component of a directed graph given by adjacency lists: the
// nodes in it, in increasing order.
std::vector<int> largest_strong_component(const std::vector<std::vector<int>>& adjacency);

}  // namespace modus
