// The built-in skills' tuning, one struct per skill and one for what the arm skills share.
// Each number says why it is what it is.
#pragma once

namespace modus {

// sigma_loc.
struct LocomotionParams {
  // Clearance of the sampled body from every box in the search, so that the per-frame check
  // of the synthesised motion (which sees every frame, not samples) passes.
  double collision_margin_m = 0.03;
  // The root keeps this far inside the floor bounds (the body is about this wide).
  double bounds_margin_m = 0.3;
  // Expand the deformed variants of each segment (the paper's alpha): more, finer paths.
  bool use_deformations = true;
  // j: out-edges per expansion, 0 for all.
  int max_children = 0;
};

// What reach, displacement and release share: the arm's speed and clearances, its RRT.
struct ArmParams {
  double speed_rad_s = 5.0;       // no arm joint turns faster (the RRT's speed limit): a brisk human reach
  double arm_margin_m = 0.015;    // clearance of the arm from obstacles, tested at every frame
  double swivel_step_deg = 10.0;  // the IK's elbow-swivel search step when planning a grip
  // (The body under an arm layer keeps the walking's clearance, LocomotionParams'
  // collision_margin_m.)
  // The arm RRT's effort per partial motion: a skill that cannot move the arm soon gives the
  // search back to other branches (which are many) rather than insisting on this one.
  int rrt_iterations = 300;
  // The RRT samples arm offsets within this of the start and the goal configuration.
  double rrt_sample_margin_rad = 0.8;
  // What standing still costs the search, per second: half a metre of walking (standing is
  // slower than walking past, but not free).
  double standing_cost_m_per_s = 0.5;
};

// sigma_reach.
struct ReachParams {
  // Lambda: the handle within this of the root on the floor plan; beyond, the arm (0.5 m from
  // shoulder to wrist in the default database) cannot reach it from the body's place.
  double reach_distance_m = 0.9;
  // The root at least this far on the handle's side of the doorway (not standing in it).
  double front_min_m = 0.1;
  // A reach lies on a walking segment of at least this many frames (time for the arm to get there).
  int min_base_frames = 10;
  // The cost of a reach in the search (a small one: it is what the task asks for).
  double cost_m = 0.1;
  // On the final motion the grip is put exactly on the handle by IK; the difference to the
  // planned arm blends in over this many last frames.
  int final_blend_frames = 12;
};

// sigma_disp on a door.
struct DisplacementParams {
  double door_speed_deg_s = 110.0;  // the fastest the hand swings a door
  int hold_frames = 60;             // standing still while opening, at most (1 s)
  int min_hold_frames = 5;          // a standing displacement holds on at least this long
  int still_frames = 10;            // standing, it stops once the door has not moved for this long
  double min_opening_deg = 3.0;     // a displacement must open the door at least this much
  // A turn that stretches the arm beyond this share of its length is kept only when nothing
  // else holds (the handle would run away from the hand).
  double stretch_limit = 0.93;
  // The look-ahead's slack on the arm's reach before it rules a walking base out.
  double reach_slack_m = 0.05;
  double swivel_step_deg = 5.0;  // the IK's swivel search per frame, near the last frame's swivel
  double swivel_range_deg = 60.0;
  // Torso avoidance (paper 3.3): the spine turns away from the leaf by up to this, this much
  // per frame, when the leaf comes this near the chest.
  double torso_max_deg = 12.0;
  double torso_step_deg = 0.4;
  double torso_near_m = 0.3;
};

// sigma_release.
struct ReleaseParams {
  int hold_frames = 30;  // standing still while letting go (0.5 s)
};

struct SkillParams {
  LocomotionParams locomotion;
  ArmParams arm;
  ReachParams reach;
  DisplacementParams displacement;
  ReleaseParams release;
};

}  // namespace modus
