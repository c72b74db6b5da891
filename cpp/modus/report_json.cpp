#include "modus/report_json.hpp"

#include <cmath>

namespace modus {

double round_to(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

nlohmann::json graph_summary_json(const PlanningSession& session) {
  const Database& db = session.database();
  const MotionGraph& g = session.graph();
  nlohmann::json clips = nlohmann::json::array();
  for (const Clip& c : db.clips) clips.push_back({{"name", c.name}, {"label", c.label}, {"frames", c.motion.frames()}});
  int transitions = 0;
  for (const GraphEdge& e : g.edges) transitions += e.is_transition();
  return {
      {"clips", static_cast<int>(db.clips.size())},
      {"clip_list", clips},
      {"frames", db.total_frames()},
      {"fps", db.fps},
      {"joints", db.skeleton.size()},
      {"nodes", static_cast<int>(g.nodes.size())},
      {"edges", static_cast<int>(g.edges.size())},
      {"transition_edges", transitions},
      {"segments", static_cast<int>(g.segments.size())},
      {"foot_landings", g.stats.feature_count},
      {"transition_threshold_m", g.params.transition_threshold_m},
      {"transition_error_mean_m", round_to(g.stats.transition_error_mean_m, 6)},
      {"transition_error_max_m", round_to(g.stats.transition_error_max_m, 6)},
      {"build_ms", round_to(session.graph_build_ms(), 2)},
      {"source_foot_slide_mps", round_to(session.source_foot_slide_mps(), 6)},
      {"warnings", db.warnings},
  };
}

nlohmann::json plan_summary_json(const PlanningSession& session) {
  const PlanOutcome& o = session.last_plan();
  nlohmann::json j = {
      {"success", o.result.success},
      {"modes", o.modes},
      {"partial_motions", o.partial_motions},
      {"frames", o.synthesized.motion.frames()},
      {"duration_s", round_to(o.duration_s, 6)},
      {"plan_ms", round_to(o.result.plan_ms, 2)},
      {"expansions", o.result.expansions},
      {"tree_nodes", o.result.tree_nodes},
      {"start_node", o.result.start_node},
      {"goal_error_m", round_to(o.goal_error_m, 6)},
      {"collisions", o.collisions.frames_in_collision},
  };
  if (!o.result.success) {
    j["reason"] = o.result.reason;
    j["closest_approach_m"] = round_to(o.result.best_distance_m, 6);
  } else {
    j["foot_slide_mps"] = round_to(o.quality.foot_slide_mps, 6);
    j["source_foot_slide_mps"] = round_to(o.source_foot_slide_mps, 6);
    j["max_joint_speed_mps"] = round_to(o.quality.max_joint_speed_mps, 6);
    if (o.collisions.frames_in_collision) {
      j["first_collision_frame"] = o.collisions.first_frame;
      j["first_collision_with"] = o.collisions.first_box;
    }
  }
  return j;
}

}  // namespace modus
