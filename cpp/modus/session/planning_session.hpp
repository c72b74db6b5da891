// The whole pipeline behind one object, for the front ends (CLI, WebAssembly): a database
// of clips, its motion graph, a scene, and the last plan with its synthesised motion.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "modus/body/body_model.hpp"
#include "modus/graph/motion_graph.hpp"
#include "modus/io/motion_import.hpp"
#include "modus/motion/database.hpp"
#include "modus/motion/layered_motion.hpp"
#include "modus/planner/multimodal_planner.hpp"
#include "modus/quality/motion_quality.hpp"
#include "modus/skills/manipulation_context.hpp"
#include "modus/synthesis/motion_synthesis.hpp"
#include "modus/world/scene.hpp"

namespace modus {

struct PlanOutcome {
  PlanResult result;
  SynthesizedMotion synthesized;
  std::vector<GroundPose> path;            // ground-projected root per frame
  std::vector<std::string> modes;          // mode of each run of partial motions
  std::map<std::string, int> mode_frames;  // frames made in each mode
  int partial_motions = 0;
  CollisionReport collisions;
  QualityReport quality;
  double goal_error_m = 0.0;
  // Foot sliding of the very source frames the plan is made of, unblended: the yardstick
  // for quality.foot_slide_mps.
  double source_foot_slide_mps = 0.0;
  double duration_s = 0.0;
  // The scene's objects and the hands, per frame.
  std::vector<std::vector<double>> door_angles;  // [door][frame], radians
  std::vector<HandContact> contact;              // per frame: the door a hand holds, or -1
  std::vector<int> frame_modes;                  // per frame: the mode it was made in
  int contact_frames = 0;
  double hand_target_error_m = 0.0;  // the largest grip-to-handle distance over contact frames
  // Per door: the widest it stood open, and its angle when the root crossed the doorway (NaN
  // when the root never went through it).
  std::vector<double> door_max_angle, door_angle_at_passage;
};

class PlanningSession {
 public:
  void add_clip(const std::string& name, const std::string& label, const std::string& bvh_text,
                const ImportOptions& options = {});
  void clear_clips();
  // Builds the graph of the clips added so far; returns the build time in milliseconds.
  double build_graph(const GraphParams& params = {});
  // Loads a graph saved with save_graph for the clips added so far (throws InputError).
  double load_graph(const std::vector<uint8_t>& bytes, const std::string& source);
  // Changing the clips, the graph or the scene abandons a plan under way.
  void set_scene(const Scene& scene) {
    search_.reset();
    scene_ = scene;
    has_scene_ = true;
  }

  // Plans from the scene's start to the request's goal; the request's start is replaced by
  // the scene's. Requires a graph and a scene (throws std::logic_error otherwise).
  const PlanOutcome& plan(PlanRequest request);
  // The same in slices: begin, then continue until it returns true (the outcome is then in
  // last_plan()); cancel makes the next slice finish with reason "cancelled".
  void begin_plan(PlanRequest request);
  bool continue_plan(double slice_ms);
  void cancel_plan();
  bool planning() const { return search_ != nullptr; }
  PlanProgress plan_progress() const;
  const Task& task() const { return task_; }
  void set_task(const Task& task) {
    search_.reset();
    task_ = task;
  }
  // Sigma: locomotion, and any skill registered here. A factory makes the skill for one plan
  // (it may keep references to the session and the request, which outlive the plan).
  using SkillFactory = std::function<std::unique_ptr<Skill>(const PlanningSession&, const PlanRequest&)>;
  void register_skill(const std::string& name, SkillFactory factory);
  std::vector<std::string> skill_names() const;
  static std::vector<std::string> builtin_skill_names() { return {"locomotion", "reach", "displace", "release"}; }

  const Database& database() const { return db_; }
  const MotionGraph& graph() const { return graph_; }
  const BodyModel& body() const { return body_; }
  const JointMap& joints() const { return joints_; }
  const ManipulationBody& manipulation_body() const { return *manipulation_; }
  // The manipulation skills' parameters, for the next plans.
  ManipulationParams& manipulation_params() { return manipulation_params_; }
  const Scene& scene() const { return scene_; }
  bool has_graph() const { return has_graph_; }
  bool has_scene() const { return has_scene_; }
  const PlanOutcome& last_plan() const { return outcome_; }
  double graph_build_ms() const { return build_ms_; }
  // Foot sliding over every frame of the source clips.
  double source_foot_slide_mps() const;
  const FootSlideMeter& foot_slide_meter() const { return meter_; }

 private:
  void finish_plan();
  void measure_manipulation();

  template <class MakeGraph>
  double install_graph(MakeGraph make);

  Database db_;
  MotionGraph graph_;
  JointMap joints_;
  BodyModel body_;
  FootSlideMeter meter_;
  Scene scene_;
  PlanOutcome outcome_;
  Task task_ = locomotion_task();
  PlanRequest request_;  // of the plan under way: skills and search refer to it
  std::vector<std::pair<std::string, SkillFactory>> factories_;
  std::vector<std::unique_ptr<Skill>> skills_;  // of the plan under way, or the last
  std::unique_ptr<ManipulationBody> manipulation_;
  ManipulationParams manipulation_params_;
  std::unique_ptr<WorldStates> worlds_;  // of the plan under way, or the last
  std::unique_ptr<MultimodalSearch> search_;
  bool has_graph_ = false, has_scene_ = false;
  double build_ms_ = 0.0;
};

}  // namespace modus
