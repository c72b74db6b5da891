// embind bindings: a thin shell over PlanningSession. One convention for every call that can
// fail: it returns JSON text, an object with "error" (the message) when it failed, because an
// exception escaping into JS is only a number with Emscripten 3.1.6. Types for JS callers are
// in modus.d.ts.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "modus/io/mannequin_glb.hpp"
#include "modus/io/report_json.hpp"
#include "modus/io/scene_geometry_json.hpp"
#include "modus/io/scene_json.hpp"
#include "modus/session/planning_session.hpp"
#include "modus/skills/locomotion_skill.hpp"
#include "modus/viz/graph_plots.hpp"

namespace {

using emscripten::val;
using nlohmann::json;

// The call's JSON, or {"error": what it threw}.
template <class Call>
std::string reply(Call call) {
  try {
    return call().dump();
  } catch (const std::exception& e) {
    return json{{"error", e.what()}}.dump();
  }
}

class Planner {
 public:
  std::string addClip(const std::string& name, const std::string& bvh, const std::string& label, int first, int last) {
    return reply([&] {
      modus::ImportOptions options;
      options.first_frame = first;
      options.last_frame = last;
      session_.add_clip(name, label, bvh, options);
      return json::object();
    });
  }
  void clearClips() { session_.clear_clips(); }
  std::string buildGraph() {
    return reply([&] {
      session_.build_graph();
      body_glb_.clear();
      return modus::graph_summary_json(session_.character());
    });
  }
  // A graph file made by `modus graph --out` for the clips added so far: no rebuilding.
  std::string loadGraph(const std::string& bytes) {
    return reply([&] {
      session_.load_graph(std::vector<uint8_t>(bytes.begin(), bytes.end()), "graph file");
      body_glb_.clear();
      return modus::graph_summary_json(session_.character());
    });
  }
  // {"deformation_fan", "foot_drift", "graph"}: SVG pictures of the graph.
  std::string graphPlots() const {
    return reply([&] {
      const modus::CharacterLibrary& c = session_.character();
      const modus::GraphPlots p = modus::make_graph_plots(c.database(), c.graph());
      return json{{"deformation_fan", p.deformation_fan}, {"foot_drift", p.foot_drift}, {"graph", p.graph}};
    });
  }
  // The scene, its task and its start and goal for the following plans; answers with the scene
  // as the planner tests it (boxes, walls and doors for drawing) and the task's modes.
  std::string setScene(const std::string& text) {
    return reply([&] {
      modus::SceneFile file = modus::read_scene_file(text, "scene", session_.skills().names());
      session_.set_scene(file.scene);
      session_.set_task(file.task.value_or(modus::locomotion_task()));
      query_ = file.query;
      return json{{"geometry", modus::scene_geometry_json(file.scene)}, {"modes", session_.task().modes}};
    });
  }
  std::string plan(double goal_x, double goal_z, double seed, double time_limit_s) {
    return reply([&] {
      begin(goal_x, goal_z, seed, time_limit_s);
      session_.continue_plan(std::numeric_limits<double>::infinity());
      copy_motion();
      return modus::plan_summary_json(session_.last_plan());
    });
  }
  // Sliced planning, so that the worker can take a Cancel between slices: begin, then call
  // planContinue(sliceMs) until its JSON has "done": true (then it is the plan summary).
  std::string planBegin(double goal_x, double goal_z, double seed, double time_limit_s) {
    return reply([&] {
      begin(goal_x, goal_z, seed, time_limit_s);
      return json::object();
    });
  }
  std::string planContinue(double slice_ms) {
    return reply([&] {
      if (!session_.planning()) throw std::logic_error("no plan under way: call planBegin first");
      if (!session_.continue_plan(slice_ms)) {
        const modus::PlanProgress p = session_.plan_progress();
        return json{{"done", false},
                    {"expansions", p.expansions},
                    {"frontier", p.frontier},
                    {"best_distance_m", modus::round_to(p.best_distance_m, 4)},
                    {"elapsed_ms", modus::round_to(p.elapsed_ms, 1)},
                    {"solutions", p.solutions}};
      }
      copy_motion();
      json summary = modus::plan_summary_json(session_.last_plan());
      summary["done"] = true;
      return summary;
    });
  }
  void planCancel() { session_.cancel_plan(); }
  // The last plan's search tree (paper Figure 3), JSON as `modus plan --tree-out` writes.
  std::string searchTree() const {
    return reply([&] { return modus::search_tree_json(session_.last_plan()); });
  }
  std::string skeletonJson() const {
    return reply([&] {
      json joints = json::array();
      for (const modus::Joint& j : session_.character().skeleton().joints)
        joints.push_back(
            {{"name", j.name}, {"parent", j.parent}, {"offset", {j.offset.x(), j.offset.y(), j.offset.z()}}});
      return json{{"joints", joints}};
    });
  }
  double motionFps() const { return session_.has_graph() ? session_.character().fps() : 60.0; }
  int motionFrames() const { return session_.last_plan().motion.frames(); }
  int motionStride() const { return 3 + 4 * session_.clips().skeleton.size(); }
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
  std::string modeNames() const { return json(mode_names_).dump(); }
  val mannequinGlb() {
    if (body_glb_.empty() && session_.has_graph()) {
      const modus::CharacterLibrary& c = session_.character();
      body_glb_ = modus::make_mannequin_glb(c.skeleton(), c.joints(), c.body());
    }
    return val(emscripten::typed_memory_view(body_glb_.size(), body_glb_.data()));
  }

 private:
  // Starts a plan from the scene file's start to the given goal (the file's goal radius).
  void begin(double goal_x, double goal_z, double seed, double time_limit_s) {
    modus::PlanRequest request;
    request.query = query_;
    request.query.goal.x = goal_x;
    request.query.goal.z = goal_z;
    request.seed = static_cast<uint64_t>(seed);
    request.budget.time_limit_s = time_limit_s;
    session_.begin_plan(request);
  }

  // The motion, path, door tracks, modes and hand contact of the last plan, as the page reads them.
  void copy_motion() {
    motion_.clear();
    path_.clear();
    const modus::PlanReport& o = session_.last_plan();
    const modus::Motion& m = o.motion;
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
    mode_names_ = o.task.modes;
    contact_.clear();
    for (const modus::HandContact& c : o.contact) contact_.push_back(c.door);
  }

  modus::PlanningSession session_;
  modus::PlanQuery query_;  // the scene file's start and goal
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
