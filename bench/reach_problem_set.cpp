#include "reach_problem_set.hpp"

#include <algorithm>
#include <cmath>

#include "modus/core/math.hpp"
#include "modus/core/random.hpp"
#include "modus/planner/timed_rrt.hpp"
#include "modus/synthesis/motion_synthesis.hpp"

namespace modus_bench {
namespace {

using modus::GroundPose;
using modus::Vec3;

double uniform(modus::Random& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }

// A pose in front of the handle: facing the door within 35 degrees, the handle within 45
// degrees of straight ahead and 0.3 to 0.65 m away on the floor plan (farther, the arm mostly
// cannot reach it).
GroundPose pose_near(const Vec3& handle, modus::Random& rng) {
  const double heading = modus::deg_to_rad(uniform(rng, -35.0, 35.0));
  const double bearing = heading + modus::deg_to_rad(uniform(rng, -45.0, 45.0));
  const double d = uniform(rng, 0.3, 0.65);
  return {handle.x() - d * std::sin(bearing), handle.z() - d * std::cos(bearing), heading};
}

// A graph edge's step placed so that its last frame stands at `end`.
std::shared_ptr<const modus::Motion> step_ending_at(const modus::ManipulationContext& ctx,
                                                    const modus::MotionGraph& graph, int edge, const GroundPose& end) {
  const modus::Segment& segment = graph.segments[graph.edges[edge].segment];
  modus::PlanStep step;
  step.edge = edge;
  step.frames = segment.last_frame - segment.first_frame;
  auto place = [&](const GroundPose& from) {
    step.origin = from.compose(graph.edges[edge].entry);
    return ctx.step_base(step, from);
  };
  const GroundPose local_end = place(GroundPose{}).ground(step.frames);
  const GroundPose from = end.compose(local_end.relative(GroundPose{}));
  return std::make_shared<const modus::Motion>(place(from));
}

// The side whose shoulder is nearer the handle on the last frame first.
std::vector<modus::Side> sides_by_nearness(const modus::ManipulationBody& body, const modus::Motion& m,
                                           const Vec3& handle) {
  std::vector<Vec3> wp(body.skeleton().size());
  std::vector<modus::Quat> wr(body.skeleton().size());
  const int n = m.frames() - 1;
  modus::forward_kinematics(body.skeleton(), m.root_positions[n], m.pose(n), wp.data(), wr.data());
  const double left = (wp[body.arm(modus::Side::Left).shoulder] - handle).norm();
  const double right = (wp[body.arm(modus::Side::Right).shoulder] - handle).norm();
  if (left < right) return {modus::Side::Left, modus::Side::Right};
  return {modus::Side::Right, modus::Side::Left};
}

enum class Verdict { Ok, IkFailed, TooFast, EndsInvalid };

// make_reach_problem, then the conditions a planner needs to have any chance.
Verdict make_problem(modus::ManipulationContext& ctx, const modus::Motion& base, const std::vector<modus::Box>& boxes,
                     modus::Side side, modus::ReachProblem& out) {
  if (!modus::make_reach_problem(ctx, base, boxes, 0, modus::DoorFace::Front, 0.0, side, out)) return Verdict::IkFailed;
  const modus::TimedRrtProblem& p = out.rrt;
  if ((p.goal - p.start).cwiseAbs().maxCoeff() > p.max_step * (p.goal_frame - p.start_frame)) return Verdict::TooFast;
  if (!p.valid(p.start, p.start_frame) || !p.valid(p.goal, p.goal_frame)) return Verdict::EndsInvalid;
  return Verdict::Ok;
}

// The planner's own test of the eased straight path: plan_timed_rrt with no iterations.
bool direct_free(const modus::TimedRrtProblem& p) {
  modus::Random rng(1);
  modus::TimedRrtOptions o;
  o.max_iterations = 0;
  o.try_direct = true;
  return modus::plan_timed_rrt(p, rng, o).direct;
}

// A thin box standing around the hand's place midway along the eased straight path, its top
// a little above the hand: the straight path runs into it, the hand can go over or around.
modus::Box box_across(const modus::ManipulationBody& body, const modus::Motion& base, modus::Side side,
                      const modus::TimedRrtProblem& p, modus::Random& rng) {
  const int n = p.goal_frame - p.start_frame;
  const std::vector<modus::RrtConfig> path = modus::eased_path(p.start, p.goal, n);
  const int k = std::clamp(static_cast<int>(std::lround(uniform(rng, 0.3, 0.7) * n)), 1, n - 1);
  std::vector<modus::Quat> pose(base.pose(k), base.pose(k) + base.joint_count);
  body.apply_arm_offsets(side, path[k], base.pose(k), pose.data());
  const Vec3 hand = body.grip_point(base.root_positions[k], pose.data(), side);
  modus::Box b;
  b.center_x = hand.x();
  b.center_z = hand.z();
  b.half_x = uniform(rng, 0.08, 0.2);
  b.half_z = uniform(rng, 0.01, 0.02);
  b.height = hand.y() + uniform(rng, 0.03, 0.12);
  b.set_yaw(uniform(rng, 0.0, modus::kPi));
  b.name = "bench_box";
  return b;
}

}  // namespace

std::vector<ReachCase> make_reach_cases(modus::ManipulationContext& ctx, const modus::MotionGraph& graph, int count,
                                        bool blocked, uint64_t seed, ReachSetStats& stats) {
  const modus::ManipulationBody& body = ctx.body;
  const Vec3 handle = ctx.scene.doors.at(0).handle_point(0.0);
  const std::vector<modus::Box> scene_boxes = ctx.worlds.obstacles(0);  // walls and the closed leaf
  modus::Random rng(seed);
  std::vector<ReachCase> cases;
  const int max_draws = 200 * count;
  while (static_cast<int>(cases.size()) < count && stats.drawn < max_draws) {
    stats.drawn++;
    ReachCase c;
    c.blocked = blocked;
    c.base_kind = cases.size() % 2 == 0 ? "hold" : "step";
    const GroundPose pose = pose_near(handle, rng);
    if (c.base_kind == "hold") {
      const int node = rng.below(static_cast<int>(graph.nodes.size()));
      c.base = std::make_shared<const modus::Motion>(
          modus::hold_base(ctx.character.database(), graph, node, pose, 40 + rng.below(31)));
    } else {
      c.base = step_ending_at(ctx, graph, rng.below(static_cast<int>(graph.edges.size())), pose);
    }
    c.frames = c.base->frames() - 1;
    c.pose = c.base->ground(c.frames);
    Verdict v = Verdict::IkFailed;
    for (modus::Side side : sides_by_nearness(body, *c.base, handle)) {
      v = make_problem(ctx, *c.base, scene_boxes, side, c.problem);
      c.side = side;
      if (v != Verdict::IkFailed) break;
    }
    if (v == Verdict::IkFailed) stats.ik_failed++;
    if (v == Verdict::TooFast) stats.too_fast++;
    if (v == Verdict::EndsInvalid) stats.ends_invalid++;
    if (v != Verdict::Ok) continue;
    if (blocked) {
      bool found = false;
      for (int attempt = 0; attempt < 20 && !found; ++attempt) {
        std::vector<modus::Box> boxes = scene_boxes;
        boxes.push_back(box_across(body, *c.base, c.side, c.problem.rrt, rng));
        modus::ReachProblem with_box;
        found = make_problem(ctx, *c.base, boxes, c.side, with_box) == Verdict::Ok && !direct_free(with_box.rrt);
        if (found) c.problem = std::move(with_box);
      }
      if (!found) {
        stats.box_not_found++;
        continue;
      }
    }
    c.direct_free = direct_free(c.problem.rrt);
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace modus_bench
