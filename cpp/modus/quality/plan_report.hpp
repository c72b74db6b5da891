// What a finished plan is, measured independently of how the search made it: the motion and
// its tracks, the modes it went through, collisions with the scene and with itself, foot
// sliding against the source frames it is made of, and the manipulation figures (the hand on
// the handle, how far each door opened and whether the body went through it). The CLI's JSON
// and the bindings report this, nothing else.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "modus/character/character_library.hpp"
#include "modus/planner/plan_query.hpp"
#include "modus/planner/plan_types.hpp"
#include "modus/planner/task.hpp"
#include "modus/quality/motion_quality.hpp"
#include "modus/synthesis/plan_assembly.hpp"
#include "modus/world/scene.hpp"

namespace modus {

struct DoorReport {
  std::string name;
  double max_angle = 0.0;         // the widest it stood open, radians
  double angle_at_passage = 0.0;  // its angle when the root crossed the doorway; NaN when it never did
  // The smallest distance from the body (any capsule) to the leaf over the frames the body
  // crosses the doorway in (the root within kPassageDepth of its plane): how wide "opened wide
  // enough" was. NaN when the body never crossed.
  double clearance_at_passage = 0.0;
};

struct PlanReport {
  PlanResult result;  // the search's answer and figures
  Task task;          // its modes and skills, by name
  // The motion, every layer on (empty when the plan failed), and what was made per frame.
  Motion motion;
  std::vector<int> step_of_frame, frame_modes;
  std::vector<std::vector<double>> door_angles;  // [door][frame], radians
  std::vector<HandContact> contact;              // per frame: the door a hand holds, or -1
  std::vector<GroundPose> path;                  // ground-projected root per frame
  std::vector<std::string> modes;                // mode of each run of frames, in order
  std::map<std::string, int> mode_frames;        // frames made in each mode
  int partial_motions = 0;
  CollisionReport collisions;
  QualityReport quality;
  double goal_error_m = 0.0;
  // Foot sliding of the very source frames the plan is made of, unblended: the yardstick for
  // quality.foot_slide_mps.
  double source_foot_slide_mps = 0.0;
  double duration_s = 0.0;
  int contact_frames = 0;
  double hand_target_error_m = 0.0;  // the largest grip-to-handle distance over contact frames
  std::vector<DoorReport> doors;     // per scene door
};

// The report of a plan the search answered with `result` and assembly made `assembled` of.
PlanReport evaluate(const CharacterLibrary& character, const Scene& scene, const PlanQuery& query, const Task& task,
                    PlanResult result, AssembledPlan assembled);

}  // namespace modus
