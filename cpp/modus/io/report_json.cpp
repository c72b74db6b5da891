#include "modus/io/report_json.hpp"

#include <algorithm>
#include <cmath>

namespace modus {

double round_to(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

namespace {

// The range of heading change one segment can make: over the original segments, and over
// every variant with the deformations.
nlohmann::json turning_range(const MotionGraph& g) {
  double lo = 1e9, hi = -1e9, dlo = 1e9, dhi = -1e9;
  for (const Segment& s : g.segments)
    for (int v = 0; v < s.variants(); ++v) {
      const double turn = rad_to_deg(s.variant_track(v).root.back().heading);
      if (v == 0) lo = std::min(lo, turn), hi = std::max(hi, turn);
      dlo = std::min(dlo, turn), dhi = std::max(dhi, turn);
    }
  return {{"original", {round_to(lo, 3), round_to(hi, 3)}}, {"deformed", {round_to(dlo, 3), round_to(dhi, 3)}}};
}

}  // namespace

nlohmann::json graph_summary_json(const CharacterLibrary& character) {
  const Database& db = character.database();
  const MotionGraph& g = character.graph();
  nlohmann::json clips = nlohmann::json::array();
  for (const Clip& c : db.clips) clips.push_back({{"name", c.name}, {"label", c.label}, {"frames", c.motion.frames()}});
  int transitions = 0, edges_deformed = 0, nodes_deformed = 0;
  for (const GraphEdge& e : g.edges) {
    transitions += e.is_transition();
    edges_deformed += g.segments[e.segment].variants();
  }
  // A node with its segment's deformations counts once per variant, as the paper's 125 nodes became 625.
  for (const GraphNode& n : g.nodes) {
    int variants = 1;
    for (const Segment& s : g.segments)
      if (s.clip == n.clip && s.first_frame == n.frame) variants = s.variants();
    nodes_deformed += variants;
  }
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
      {"nodes_deformed", nodes_deformed},
      {"edges_deformed", edges_deformed},
      {"deformation_angles_deg", g.params.deformation_angles_deg},
      {"deformation_quality_max_m2", g.params.deformation_quality_max_m2},
      {"deformations_rejected", g.stats.deformations_rejected},
      {"foot_slide_m", round_to(std::sqrt(g.stats.deformation_quality_mean_m2), 6)},
      {"turning_range_deg", turning_range(g)},
      {"transition_threshold_m", g.params.transition_threshold_m},
      {"transition_error_mean_m", round_to(g.stats.transition_error_mean_m, 6)},
      {"transition_error_max_m", round_to(g.stats.transition_error_max_m, 6)},
      {"build_ms", round_to(character.build_ms(), 2)},
      {"source_foot_slide_mps", round_to(character.source_foot_slide_mps(), 6)},
      {"warnings", db.warnings},
  };
}

nlohmann::json search_tree_json(const PlanReport& report) {
  const PlanResult& r = report.result;
  const Task& task = report.task;
  nlohmann::json nodes = nlohmann::json::array();
  // Node k of the list is search-tree node k + 1; parent -1 is the start.
  for (const PlanTreeNode& n : r.tree)
    nodes.push_back({{"parent", n.parent - 1},
                     {"mode", task.modes[n.mode]},
                     {"skill", task.skills[n.skill].skill},
                     {"layered", n.layered},
                     {"from", {round_to(n.x0, 4), round_to(n.z0, 4)}},
                     {"to", {round_to(n.x1, 4), round_to(n.z1, 4)}}});
  nlohmann::json solution = nlohmann::json::array();
  for (const PlanStep& s : r.steps) solution.push_back({round_to(s.origin.x, 4), round_to(s.origin.z, 4)});
  return {{"nodes", nodes}, {"solution_path", solution}, {"solutions", r.solutions.size()}};
}

nlohmann::json plan_summary_json(const PlanReport& o) {
  const Task& task = o.task;
  nlohmann::json j = {
      {"success", o.result.success},
      {"modes", o.modes},
      {"partial_motions", o.partial_motions},
      {"deformed_steps", static_cast<int>(std::count_if(o.result.steps.begin(), o.result.steps.end(),
                                                        [](const PlanStep& s) { return s.variant > 0; }))},
      {"frames", o.motion.frames()},
      {"duration_s", round_to(o.duration_s, 6)},
      {"plan_ms", round_to(o.result.plan_ms, 2)},
      {"expansions", o.result.expansions},
      {"tree_nodes", o.result.tree_nodes},
      {"culled_nodes", o.result.culled_nodes},
      {"frontier_max", o.result.frontier_max},
      {"skill_calls", o.result.skill_calls},
      {"solutions", static_cast<int>(o.result.solutions.size())},
      {"mode_frames", o.mode_frames},
      {"start_node", o.result.start_node},
      {"goal_error_m", round_to(o.goal_error_m, 6)},
      {"collisions", o.collisions.frames_in_collision},
  };
  nlohmann::json skills = nlohmann::json::array();
  for (size_t k = 0; k < o.result.skills.size(); ++k) {
    const SkillStats& st = o.result.skills[k];
    skills.push_back({{"skill", st.name},
                      {"from", task.modes[task.skills[k].from_modes.front()]},
                      {"calls", st.calls},
                      {"children", st.children},
                      {"ms", round_to(st.ms, 1)}});
  }
  j["skill_stats"] = skills;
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
    j["self_collisions"] = o.collisions.self_collision_frames;
    if (o.collisions.self_collision_frames) {
      j["first_self_collision_frame"] = o.collisions.first_self_frame;
      j["first_self_collision_pair"] = o.collisions.first_self_pair;
    }
    if (!o.doors.empty()) {
      // The first door's figures at the top level (the scenes have one); every door's in "doors".
      nlohmann::json doors = nlohmann::json::array();
      for (const DoorReport& d : o.doors) {
        const double passage = d.angle_at_passage;
        doors.push_back({{"name", d.name},
                         {"max_angle_deg", round_to(rad_to_deg(d.max_angle), 3)},
                         {"clearance_at_passage_m", std::isnan(d.clearance_at_passage)
                                                        ? nlohmann::json()
                                                        : nlohmann::json(round_to(d.clearance_at_passage, 4))},
                         {"angle_at_passage_deg",
                          std::isnan(passage) ? nlohmann::json() : nlohmann::json(round_to(rad_to_deg(passage), 3))},
                         {"passed", !std::isnan(passage)}});
      }
      j["door_max_angle_deg"] = doors[0]["max_angle_deg"];
      j["door_angle_at_passage_deg"] = doors[0]["angle_at_passage_deg"];
      j["passed_doorway"] = doors[0]["passed"];
      j["doors"] = doors;
      j["hand_target_error_m"] = round_to(o.hand_target_error_m, 6);
      j["contact_frames"] = o.contact_frames;
    }
  }
  return j;
}

nlohmann::json plan_json(const PlanReport& o, const Skeleton& s) {
  const Motion& m = o.motion;
  nlohmann::json j = plan_summary_json(o);
  nlohmann::json joints = nlohmann::json::array();
  for (const Joint& joint : s.joints) joints.push_back({{"name", joint.name}, {"parent", joint.parent}});
  nlohmann::json frames = nlohmann::json::array();
  const Task& task = o.task;
  for (int f = 0; f < m.frames(); ++f) {
    nlohmann::json rotations = nlohmann::json::array();
    for (int k = 0; k < m.joint_count; ++k) {
      const Quat& q = m.pose(f)[k];
      rotations.push_back({round_to(q.x(), 6), round_to(q.y(), 6), round_to(q.z(), 6), round_to(q.w(), 6)});
    }
    const Vec3& r = m.root_positions[f];
    nlohmann::json frame = {{"root", {round_to(r.x(), 5), round_to(r.y(), 5), round_to(r.z(), 5)}},
                            {"rotations", rotations},
                            {"mode", task.modes[o.frame_modes[f]]},
                            {"contact", o.contact[f].door >= 0}};
    frames.push_back(frame);
  }
  nlohmann::json objects = nlohmann::json::array();
  for (size_t d = 0; d < o.doors.size(); ++d) {
    nlohmann::json angles = nlohmann::json::array();
    for (double a : o.door_angles[d]) angles.push_back(round_to(rad_to_deg(a), 4));
    objects.push_back({{"name", o.doors[d].name}, {"kind", "door"}, {"angle_deg", angles}});
  }
  j["fps"] = m.fps;
  j["units"] = {{"length", "m"}, {"angle", "deg"}, {"rotation", "quaternion xyzw, local to the parent joint"}};
  j["skeleton"] = {{"joints", joints}};
  j["frames"] = frames;
  j["objects"] = objects;
  return j;
}

}  // namespace modus
