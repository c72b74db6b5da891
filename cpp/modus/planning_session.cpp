#include "modus/planning_session.hpp"

#include <chrono>
#include <stdexcept>

#include "modus/foot_lock.hpp"
#include "modus/graph_file.hpp"

namespace modus {

void PlanningSession::add_clip(const std::string& name, const std::string& label, const std::string& bvh_text,
                               const ImportOptions& options) {
  add_bvh_clip(db_, name, label, bvh_text, options);
  has_graph_ = false;
}

void PlanningSession::clear_clips() {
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
  has_graph_ = false;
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
  if (!has_graph_) throw std::logic_error("no motion graph: load clips and build the graph first");
  if (!has_scene_) throw std::logic_error("no scene set");
  request.start = scene_.start;
  outcome_ = PlanOutcome{};
  outcome_.result = plan_locomotion(graph_, scene_, request);
  if (!outcome_.result.success) return outcome_;
  outcome_.synthesized = synthesize_plan(db_, graph_, outcome_.result, scene_.start);
  lock_feet(db_.skeleton, meter_, outcome_.synthesized.motion);
  const Motion& m = outcome_.synthesized.motion;
  for (int f = 0; f < m.frames(); ++f) outcome_.path.push_back(m.ground(f));
  outcome_.partial_motions = static_cast<int>(outcome_.result.steps.size());
  // Modes in order, one entry per run of partial motions in the same mode; frames per mode.
  const Task task = locomotion_task();
  for (const PlanStep& step : outcome_.result.steps) {
    const std::string& mode = task.modes[step.mode];
    if (outcome_.modes.empty() || outcome_.modes.back() != mode) outcome_.modes.push_back(mode);
    outcome_.mode_frames[mode] += step.frames;
  }
  outcome_.collisions = check_collisions(db_.skeleton, body_, scene_, m);
  outcome_.quality = measure_quality(db_.skeleton, meter_, m);
  SlideTally source;
  for (const PlanStep& step : outcome_.result.steps) {
    const Segment& seg = graph_.segments[graph_.edges[step.edge].segment];
    tally_foot_slide(db_.skeleton, meter_, db_.clips[seg.clip].motion, seg.first_frame, seg.first_frame + step.frames,
                     source);
  }
  outcome_.source_foot_slide_mps = source.mps();
  const GroundPose& end = outcome_.path.back();
  outcome_.goal_error_m = planar_length(end.x - request.goal_x, end.z - request.goal_z);
  outcome_.duration_s = (m.frames() - 1) / m.fps;
  return outcome_;
}

double PlanningSession::source_foot_slide_mps() const {
  SlideTally tally;
  for (const Clip& c : db_.clips) tally_foot_slide(db_.skeleton, meter_, c.motion, 0, c.motion.frames() - 1, tally);
  return tally.mps();
}

}  // namespace modus
