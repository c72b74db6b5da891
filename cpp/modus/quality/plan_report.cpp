#include "modus/quality/plan_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modus/body/self_collision.hpp"

namespace modus {
namespace {

// The hand's grip against the handle over the frames it holds it.
void measure_contact(const Skeleton& sk, PlanReport& r) {
  std::vector<Vec3> wp(sk.size());
  std::vector<Quat> wr(sk.size());
  for (int f = 0; f < r.motion.frames(); ++f) {
    const HandContact& c = r.contact[f];
    if (c.door < 0) continue;
    forward_kinematics(sk, r.motion.root_positions[f], r.motion.pose(f), wp.data(), wr.data());
    const Vec3 grip = wp[c.wrist] + wr[c.wrist] * c.grip_in_hand;
    r.hand_target_error_m = std::max(r.hand_target_error_m, (grip - c.handle).norm());
    r.contact_frames++;
  }
}

// The frames a passage spans: the root within this of the doorway's plane, either side.
constexpr double kPassageDepth = 0.5;

// The body's smallest distance to the leaf at a frame.
double leaf_clearance(const CharacterLibrary& c, const Motion& m, int f, const Box& leaf) {
  const Skeleton& s = c.skeleton();
  std::vector<Vec3> wp(s.size()), points;
  std::vector<Quat> wr(s.size());
  forward_kinematics(s, m.root_positions[f], m.pose(f), wp.data(), wr.data());
  capsule_points(s, c.body(), wp.data(), wr.data(), points);
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < c.body().capsules.size(); ++k)
    best = std::min(best, std::sqrt(segment_box_squared_distance(points[2 * k], points[2 * k + 1], leaf)) -
                              c.body().capsules[k].radius);
  return best;
}

// Per door: the widest it stood open, its angle when the root went through the doorway (where
// the root changes sides within the door's width) and the body's clearance from the leaf then.
DoorReport measure_door(const CharacterLibrary& c, const Door& door, const std::vector<double>& angle,
                        const Motion& m) {
  DoorReport d;
  d.name = door.name;
  d.max_angle = *std::max_element(angle.begin(), angle.end());
  d.angle_at_passage = d.clearance_at_passage = std::numeric_limits<double>::quiet_NaN();
  const Vec3 along = door.hinge_to_edge();
  for (int f = 1; f < m.frames(); ++f) {
    const double a = front_distance(door, m.root_positions[f - 1].x(), m.root_positions[f - 1].z());
    const double b = front_distance(door, m.root_positions[f].x(), m.root_positions[f].z());
    if ((a > 0.0) == (b > 0.0)) continue;
    const double offset =
        (m.root_positions[f].x() - door.center_x) * along.x() + (m.root_positions[f].z() - door.center_z) * along.z();
    if (std::abs(offset) > 0.5 * door.width) continue;
    d.angle_at_passage = angle[f];
    // The crossing: back and on from here while the root stays near the doorway's plane.
    double clearance = std::numeric_limits<double>::infinity();
    auto near = [&](int g) {
      return std::abs(front_distance(door, m.root_positions[g].x(), m.root_positions[g].z())) <= kPassageDepth;
    };
    for (int g = f; g >= 0 && near(g); --g)
      clearance = std::min(clearance, leaf_clearance(c, m, g, door.leaf_box(angle[g])));
    for (int g = f + 1; g < m.frames() && near(g); ++g)
      clearance = std::min(clearance, leaf_clearance(c, m, g, door.leaf_box(angle[g])));
    d.clearance_at_passage =
        std::isnan(d.clearance_at_passage) ? clearance : std::min(d.clearance_at_passage, clearance);
  }
  return d;
}

}  // namespace

PlanReport evaluate(const CharacterLibrary& character, const Scene& scene, const PlanQuery& query, const Task& task,
                    PlanResult result, AssembledPlan assembled) {
  PlanReport r;
  r.result = std::move(result);
  r.task = task;
  if (!r.result.success) return r;
  const Skeleton& sk = character.skeleton();
  r.motion = std::move(assembled.layered.motion);
  r.door_angles = std::move(assembled.layered.door_angles);
  r.contact = std::move(assembled.layered.contact);
  r.step_of_frame = std::move(assembled.step_of_frame);
  r.frame_modes = std::move(assembled.frame_modes);
  const Motion& m = r.motion;
  for (int f = 0; f < m.frames(); ++f) r.path.push_back(m.ground(f));
  r.partial_motions = static_cast<int>(r.result.steps.size());
  // Modes in order, one entry per run of frames in the same mode; frames per mode.
  for (int f = 1; f < m.frames(); ++f) {
    const std::string& mode = task.modes[r.frame_modes[f]];
    if (r.modes.empty() || r.modes.back() != mode) r.modes.push_back(mode);
    r.mode_frames[mode]++;
  }
  r.collisions = check_collisions(sk, character.joints(), character.body(), scene, m, r.door_angles);
  measure_contact(sk, r);
  for (size_t d = 0; d < scene.doors.size(); ++d)
    r.doors.push_back(measure_door(character, scene.doors[d], r.door_angles[d], m));
  r.quality = measure_quality(sk, character.foot_slide_meter(), m);
  SlideTally source;
  const MotionGraph& graph = character.graph();
  for (const PlanStep& step : r.result.steps) {
    if (step.superimposed || step.edge < 0) continue;
    const Segment& seg = graph.segments[graph.edges[step.edge].segment];
    tally_foot_slide(sk, character.foot_slide_meter(), character.database().clips[seg.clip].motion, seg.first_frame,
                     seg.first_frame + step.frames, source);
  }
  r.source_foot_slide_mps = source.mps();
  const GroundPose& end = r.path.back();
  r.goal_error_m = planar_length(end.x - query.goal.x, end.z - query.goal.z);
  r.duration_s = (m.frames() - 1) / m.fps;
  return r;
}

}  // namespace modus
