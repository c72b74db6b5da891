// embind bindings: a thin shell over PlanningSession. Every call returns strings (JSON or an
// error message) instead of throwing, because an exception escaping into JS is only a number
// with Emscripten 3.1.6. Types for JS callers are in modus.d.ts.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "modus/core/input_error.hpp"
#include "modus/io/mannequin_glb.hpp"
#include "modus/io/scene_json.hpp"
#include "modus/io/task_json.hpp"
#include "modus/session/planning_session.hpp"
#include "modus/session/report_json.hpp"
#include "modus/viz/graph_plots.hpp"

namespace {

using emscripten::val;

std::string error_json(const std::string& message) { return nlohmann::json{{"error", message}}.dump(); }

class Planner {
 public:
  std::string addClip(const std::string& name, const std::string& bvh, const std::string& label, int first, int last) {
    try {
      modus::ImportOptions options;
      options.unit_m = 0.0;
      options.first_frame = first;
      options.last_frame = last;
      session_.add_clip(name, label, bvh, options);
      return "";
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  void clearClips() { session_.clear_clips(); }
  std::string buildGraph() {
    try {
      session_.build_graph();
      body_glb_.clear();
      return modus::graph_summary_json(session_).dump();
    } catch (const std::exception& e) {
      return error_json(e.what());
    }
  }
  // A graph file made by `modus graph --out` for the clips added so far: no rebuilding.
  std::string loadGraph(const std::string& bytes) {
    try {
      session_.load_graph(std::vector<uint8_t>(bytes.begin(), bytes.end()), "graph file");
      body_glb_.clear();
      return modus::graph_summary_json(session_).dump();
    } catch (const std::exception& e) {
      return error_json(e.what());
    }
  }
  // {"deformation_fan", "foot_drift", "graph"}: SVG pictures of the graph.
  std::string graphPlots() const {
    if (!session_.has_graph()) return error_json("no motion graph yet");
    const modus::GraphPlots p = modus::make_graph_plots(session_.database(), session_.graph());
    return nlohmann::json{{"deformation_fan", p.deformation_fan}, {"foot_drift", p.foot_drift}, {"graph", p.graph}}
        .dump();
  }
  std::string setScene(const std::string& json) {
    try {
      session_.set_scene(modus::parse_scene_json(json, "scene"));
      session_.set_task(modus::parse_task_json(json, "scene", session_.skill_names()));
      return "";
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  std::string plan(double goal_x, double goal_z, double seed, double time_limit_s) {
    const std::string started = planBegin(goal_x, goal_z, seed, time_limit_s);
    if (!started.empty()) return started;
    try {
      session_.continue_plan(std::numeric_limits<double>::infinity());
      copy_motion();
      return modus::plan_summary_json(session_).dump();
    } catch (const std::exception& e) {
      return error_json(e.what());
    }
  }
  // Sliced planning, so that the worker can take a Cancel between slices: begin, then call
  // planContinue(sliceMs) until its JSON has "done": true (then it is the plan summary).
  std::string planBegin(double goal_x, double goal_z, double seed, double time_limit_s) {
    try {
      modus::PlanRequest request;
      request.goal_x = goal_x;
      request.goal_z = goal_z;
      request.goal_radius = session_.scene().goal_radius;
      request.seed = static_cast<uint64_t>(seed);
      request.time_limit_s = time_limit_s;
      session_.begin_plan(request);
      return "";
    } catch (const std::exception& e) {
      return error_json(e.what());
    }
  }
  std::string planContinue(double slice_ms) {
    try {
      if (!session_.planning()) return error_json("no plan under way: call planBegin first");
      if (!session_.continue_plan(slice_ms)) {
        const modus::PlanProgress p = session_.plan_progress();
        return nlohmann::json{{"done", false},
                              {"expansions", p.expansions},
                              {"frontier", p.frontier},
                              {"best_distance_m", modus::round_to(p.best_distance_m, 4)},
                              {"elapsed_ms", modus::round_to(p.elapsed_ms, 1)},
                              {"solutions", p.solutions}}
            .dump();
      }
      copy_motion();
      nlohmann::json summary = modus::plan_summary_json(session_);
      summary["done"] = true;
      return summary.dump();
    } catch (const std::exception& e) {
      return error_json(e.what());
    }
  }
  void planCancel() { session_.cancel_plan(); }
  // The last plan's search tree (paper Figure 3), JSON as `modus plan --tree-out` writes.
  std::string searchTree() const { return modus::search_tree_json(session_).dump(); }
  std::string skeletonJson() const {
    nlohmann::json joints = nlohmann::json::array();
    for (const modus::Joint& j : session_.database().skeleton.joints)
      joints.push_back(
          {{"name", j.name}, {"parent", j.parent}, {"offset", {j.offset.x(), j.offset.y(), j.offset.z()}}});
    return nlohmann::json{{"joints", joints}}.dump();
  }
  double motionFps() const { return session_.database().fps; }
  int motionFrames() const { return session_.last_plan().synthesized.motion.frames(); }
  int motionStride() const { return 3 + 4 * session_.database().skeleton.size(); }
  val motionView() const { return val(emscripten::typed_memory_view(motion_.size(), motion_.data())); }
  val pathView() const { return val(emscripten::typed_memory_view(path_.size(), path_.data())); }
  // The scene's objects and the hands in the last plan, one value per frame of its motion.
  int doorCount() const { return static_cast<int>(door_angles_.size()); }
  val doorAngleView(int door) const {
    if (door < 0 || door >= doorCount()) return val(emscripten::typed_memory_view(size_t{0}, path_.data()));
    const std::vector<float>& a = door_angles_[door];
    return val(emscripten::typed_memory_view(a.size(), a.data()));
  }
  val frameModeView() const { return val(emscripten::typed_memory_view(frame_modes_.size(), frame_modes_.data())); }
  val contactView() const { return val(emscripten::typed_memory_view(contact_.size(), contact_.data())); }
  // JSON array of the mode names that frameModeView() indexes.
  std::string modeNames() const { return nlohmann::json(mode_names_).dump(); }
  val mannequinGlb() {
    if (body_glb_.empty() && session_.has_graph())
      body_glb_ = modus::make_mannequin_glb(session_.database().skeleton, session_.joints(), session_.body());
    return val(emscripten::typed_memory_view(body_glb_.size(), body_glb_.data()));
  }

 private:
  // The motion, path, door tracks, modes and hand contact of the last plan, as the page reads them.
  void copy_motion() {
    motion_.clear();
    path_.clear();
    const modus::PlanOutcome& o = session_.last_plan();
    const modus::Motion& m = o.synthesized.motion;
    for (int f = 0; f < m.frames(); ++f) {
      const modus::Vec3& p = m.root_positions[f];
      motion_.insert(motion_.end(), {float(p.x()), float(p.y()), float(p.z())});
      for (int j = 0; j < m.joint_count; ++j) {
        const modus::Quat& q = m.pose(f)[j];
        motion_.insert(motion_.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
      }
      path_.insert(path_.end(), {float(p.x()), float(p.z())});
    }
    door_angles_.assign(o.door_angles.size(), {});
    for (size_t d = 0; d < o.door_angles.size(); ++d)
      door_angles_[d].assign(o.door_angles[d].begin(), o.door_angles[d].end());
    frame_modes_.assign(o.frame_modes.begin(), o.frame_modes.end());
    mode_names_ = session_.task().modes;
    contact_.clear();
    for (const modus::HandContact& c : o.contact) contact_.push_back(c.door);
  }

  modus::PlanningSession session_;
  std::vector<float> motion_, path_;
  std::vector<std::vector<float>> door_angles_;  // [door][frame], radians
  std::vector<int32_t> frame_modes_;             // per frame: index into mode_names_
  std::vector<int32_t> contact_;                 // per frame: the door a hand holds, or -1
  std::vector<std::string> mode_names_;          // the plan's task modes
  std::vector<uint8_t> body_glb_;
};

}  // namespace

EMSCRIPTEN_BINDINGS(modus) {
  emscripten::class_<Planner>("Planner")
      .constructor<>()
      .function("addClip", &Planner::addClip)
      .function("clearClips", &Planner::clearClips)
      .function("buildGraph", &Planner::buildGraph)
      .function("loadGraph", &Planner::loadGraph)
      .function("graphPlots", &Planner::graphPlots)
      .function("setScene", &Planner::setScene)
      .function("plan", &Planner::plan)
      .function("planBegin", &Planner::planBegin)
      .function("planContinue", &Planner::planContinue)
      .function("planCancel", &Planner::planCancel)
      .function("searchTree", &Planner::searchTree)
      .function("skeletonJson", &Planner::skeletonJson)
      .function("motionFps", &Planner::motionFps)
      .function("motionFrames", &Planner::motionFrames)
      .function("motionStride", &Planner::motionStride)
      .function("motionView", &Planner::motionView)
      .function("pathView", &Planner::pathView)
      .function("doorCount", &Planner::doorCount)
      .function("doorAngleView", &Planner::doorAngleView)
      .function("frameModeView", &Planner::frameModeView)
      .function("contactView", &Planner::contactView)
      .function("modeNames", &Planner::modeNames)
      .function("mannequinGlb", &Planner::mannequinGlb);
}
