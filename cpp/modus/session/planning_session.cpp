#include "modus/session/planning_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "modus/io/graph_file.hpp"
#include "modus/skills/displacement_skill.hpp"
#include "modus/skills/locomotion_skill.hpp"
#include "modus/skills/reach_skill.hpp"
#include "modus/skills/release_skill.hpp"
#include "modus/synthesis/foot_lock.hpp"

namespace modus {

void PlanningSession::add_clip(const std::string& name, const std::string& label, const std::string& bvh_text,
                               const ImportOptions& options) {
  search_.reset();
  add_bvh_clip(db_, name, label, bvh_text, options);
  has_graph_ = false;
}

void PlanningSession::clear_clips() {
  search_.reset();
  db_ = Database{};
  has_graph_ = false;
}

double PlanningSession::build_graph(const GraphParams& params) {
  return install_graph([&] { return build_motion_graph(db_, body_, joints_.feet(), params); });
}

double PlanningSession::load_graph(const std::vector<uint8_t>& bytes, const std::string& source) {
  return install_graph([&] { return modus::load_graph(bytes, source, db_, body_); });
}

template <class MakeGraph>
double PlanningSession::install_graph(MakeGraph make) {
  const auto t0 = std::chrono::steady_clock::now();
  search_.reset();
  // The body depends on the skeleton alone; a graph that fails to build or load leaves the
  // current one in place.
  joints_ = JointMap(db_.skeleton);
  body_ = make_body_model(db_.skeleton, joints_);
  graph_ = make();
  std::vector<const Motion*> motions;
  for (const Clip& c : db_.clips) motions.push_back(&c.motion);
  meter_ = make_foot_slide_meter(db_.skeleton, graph_.feet, motions);
  manipulation_ = std::make_unique<ManipulationBody>(db_, graph_, joints_, body_);
  has_graph_ = true;
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return build_ms_;
}

const PlanOutcome& PlanningSession::plan(PlanRequest request) {
  begin_plan(std::move(request));
  continue_plan(std::numeric_limits<double>::infinity());
  return outcome_;
}

void PlanningSession::begin_plan(PlanRequest request) {
  if (!has_graph_) throw std::logic_error("no motion graph: load clips and build the graph first");
  if (!has_scene_) throw std::logic_error("no scene set");
  search_.reset();
  request.start = scene_.start;
  request_ = std::move(request);
  outcome_ = PlanOutcome{};
  skills_.clear();
  worlds_ = std::make_unique<WorldStates>(scene_);
  auto manipulation =
      std::make_shared<ManipulationContext>(*manipulation_, scene_, *worlds_, request_, manipulation_params_);
  manipulation->set_fps(graph_.fps);
  skills_.push_back(std::make_unique<LocomotionSkill>(graph_, scene_, request_, *worlds_));
  skills_.push_back(std::make_unique<ReachSkill>(manipulation));
  skills_.push_back(std::make_unique<DisplacementSkill>(manipulation, graph_));
  skills_.push_back(std::make_unique<ReleaseSkill>(manipulation, graph_));
  for (const auto& [name, make] : factories_) skills_.push_back(make(*this, request_));
  std::vector<Skill*> sigma;
  for (const auto& s : skills_) sigma.push_back(s.get());
  search_ = std::make_unique<MultimodalSearch>(sigma, task_, graph_, scene_, request_, worlds_.get());
}

bool PlanningSession::continue_plan(double slice_ms) {
  if (!search_) return true;
  if (!search_->run(slice_ms)) return false;
  outcome_.result = search_->result();
  search_.reset();
  finish_plan();
  return true;
}

void PlanningSession::cancel_plan() {
  if (search_) search_->cancel();
}

PlanProgress PlanningSession::plan_progress() const { return search_ ? search_->progress() : PlanProgress{}; }

void PlanningSession::finish_plan() {
  const PlanRequest& request = request_;
  if (!outcome_.result.success) return;
  outcome_.synthesized = synthesize_plan(db_, graph_, outcome_.result, scene_.start);
  lock_feet(db_.skeleton, meter_, outcome_.synthesized.motion);
  // Layers (arm motions on top of walking, the doors they move) go on after the feet are locked.
  const std::vector<PlanStep>& steps = outcome_.result.steps;
  LayeredMotion layered;
  layered.motion = std::move(outcome_.synthesized.motion);
  layered.reset_layers(static_cast<int>(scene_.doors.size()));
  outcome_.frame_modes.assign(layered.motion.frames(), task_.start_mode);
  for (size_t s = 0; s < steps.size(); ++s) {
    int first = 0, last = -1;
    if (!layer_range(outcome_.synthesized, outcome_.result, static_cast<int>(s), first, last)) continue;
    for (int f = first; f <= last; ++f) outcome_.frame_modes[f] = steps[s].mode;
    const std::string& name = task_.skills[steps[s].skill].skill;
    for (const auto& skill : skills_)
      if (skill->name() == name) skill->superimpose(steps[s], layered, first, last);
  }
  outcome_.synthesized.motion = std::move(layered.motion);
  outcome_.door_angles = std::move(layered.door_angles);
  outcome_.contact = std::move(layered.contact);
  const Motion& m = outcome_.synthesized.motion;
  for (int f = 0; f < m.frames(); ++f) outcome_.path.push_back(m.ground(f));
  outcome_.partial_motions = static_cast<int>(steps.size());
  // Modes in order, one entry per run of frames in the same mode; frames per mode.
  for (int f = 1; f < m.frames(); ++f) {
    const std::string& mode = task_.modes[outcome_.frame_modes[f]];
    if (outcome_.modes.empty() || outcome_.modes.back() != mode) outcome_.modes.push_back(mode);
    outcome_.mode_frames[mode]++;
  }
  outcome_.collisions = check_collisions(db_.skeleton, joints_, body_, scene_, m, outcome_.door_angles);
  measure_manipulation();
  outcome_.quality = measure_quality(db_.skeleton, meter_, m);
  SlideTally source;
  for (const PlanStep& step : outcome_.result.steps) {
    if (step.superimposed || step.edge < 0) continue;
    const Segment& seg = graph_.segments[graph_.edges[step.edge].segment];
    tally_foot_slide(db_.skeleton, meter_, db_.clips[seg.clip].motion, seg.first_frame, seg.first_frame + step.frames,
                     source);
  }
  outcome_.source_foot_slide_mps = source.mps();
  const GroundPose& end = outcome_.path.back();
  outcome_.goal_error_m = planar_length(end.x - request.goal_x, end.z - request.goal_z);
  outcome_.duration_s = (m.frames() - 1) / m.fps;
}

void PlanningSession::measure_manipulation() {
  const Motion& m = outcome_.synthesized.motion;
  const Skeleton& sk = db_.skeleton;
  std::vector<Vec3> wp(sk.size());
  std::vector<Quat> wr(sk.size());
  for (int f = 0; f < m.frames(); ++f) {
    const HandContact& c = outcome_.contact[f];
    if (c.door < 0) continue;
    forward_kinematics(sk, m.root_positions[f], m.pose(f), wp.data(), wr.data());
    const Vec3 grip = wp[c.wrist] + wr[c.wrist] * c.grip_in_hand;
    outcome_.hand_target_error_m = std::max(outcome_.hand_target_error_m, (grip - c.handle).norm());
    outcome_.contact_frames++;
  }
  for (size_t d = 0; d < scene_.doors.size(); ++d) {
    const Door& door = scene_.doors[d];
    const std::vector<double>& angle = outcome_.door_angles[d];
    outcome_.door_max_angle.push_back(*std::max_element(angle.begin(), angle.end()));
    double at_passage = std::numeric_limits<double>::quiet_NaN();
    // The root goes through the doorway where it changes sides within the door's width.
    for (int f = 1; f < m.frames(); ++f) {
      const double a = front_distance(door, m.root_positions[f - 1].x(), m.root_positions[f - 1].z());
      const double b = front_distance(door, m.root_positions[f].x(), m.root_positions[f].z());
      if ((a > 0.0) == (b > 0.0)) continue;
      const Vec3 along = door.hinge_to_edge();
      const double offset =
          (m.root_positions[f].x() - door.center_x) * along.x() + (m.root_positions[f].z() - door.center_z) * along.z();
      if (std::abs(offset) <= 0.5 * door.width) at_passage = angle[f];
    }
    outcome_.door_angle_at_passage.push_back(at_passage);
  }
}

void PlanningSession::register_skill(const std::string& name, SkillFactory factory) {
  search_.reset();
  factories_.emplace_back(name, std::move(factory));
}

std::vector<std::string> PlanningSession::skill_names() const {
  std::vector<std::string> names = builtin_skill_names();
  for (const auto& f : factories_) names.push_back(f.first);
  return names;
}

double PlanningSession::source_foot_slide_mps() const {
  SlideTally tally;
  for (const Clip& c : db_.clips) tally_foot_slide(db_.skeleton, meter_, c.motion, 0, c.motion.frames() - 1, tally);
  return tally.mps();
}

}  // namespace modus
