#include "modus/planning_session.hpp"

#include <chrono>
#include <limits>
#include <stdexcept>

#include "modus/foot_lock.hpp"
#include "modus/graph_file.hpp"
#include "modus/locomotion_skill.hpp"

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
  return install_graph([&] { return build_motion_graph(db_, body_, params); });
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
  body_ = make_body_model(db_.skeleton);
  graph_ = make();
  std::vector<const Motion*> motions;
  for (const Clip& c : db_.clips) motions.push_back(&c.motion);
  meter_ = make_foot_slide_meter(db_.skeleton, graph_.feet, motions);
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
  skills_.push_back(std::make_unique<LocomotionSkill>(graph_, scene_, request_));
  for (const auto& [name, make] : factories_) skills_.push_back(make(*this, request_));
  std::vector<Skill*> sigma;
  for (const auto& s : skills_) sigma.push_back(s.get());
  search_ = std::make_unique<MultimodalSearch>(sigma, task_, graph_, scene_, request_);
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
  // Layers (arm motions on top of walking) go on after the feet are locked.
  for (size_t s = 0; s < outcome_.result.steps.size(); ++s) {
    const PlanStep& step = outcome_.result.steps[s];
    int first = 0, last = 0;
    if (!step.superimposed ||
        !superimposed_range(outcome_.synthesized, outcome_.result, static_cast<int>(s), first, last))
      continue;
    for (const auto& skill : skills_)
      if (skill->name() == task_.skills[step.skill].skill)
        skill->superimpose(step, outcome_.synthesized.motion, first, last);
  }
  const Motion& m = outcome_.synthesized.motion;
  for (int f = 0; f < m.frames(); ++f) outcome_.path.push_back(m.ground(f));
  outcome_.partial_motions = static_cast<int>(outcome_.result.steps.size());
  // Modes in order, one entry per run of partial motions in the same mode; frames per mode.
  for (size_t s = 0; s < outcome_.result.steps.size(); ++s) {
    const PlanStep& step = outcome_.result.steps[s];
    const std::string& mode = task_.modes[step.mode];
    if (outcome_.modes.empty() || outcome_.modes.back() != mode) outcome_.modes.push_back(mode);
    int first = 0, last = -1;
    if (step.superimposed) superimposed_range(outcome_.synthesized, outcome_.result, static_cast<int>(s), first, last);
    outcome_.mode_frames[mode] += step.superimposed ? last - first + 1 : step.frames;
  }
  outcome_.collisions = check_collisions(db_.skeleton, body_, scene_, m);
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
