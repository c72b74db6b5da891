#include "modus/body/arm_ik.hpp"

#include <catch2/catch.hpp>

#include "modus/core/random.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {

Quat random_rotation(Random& rng, double max_angle) {
  const Vec3 axis = Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5).normalized();
  return Quat(Eigen::AngleAxisd(max_angle * rng.uniform(), axis));
}

std::vector<const Motion*> clips_of(const Database& db) {
  std::vector<const Motion*> out;
  for (const Clip& c : db.clips) out.push_back(&c.motion);
  return out;
}

}  // namespace

TEST_CASE("arm IK: the default skeleton's arms") {
  const Database& db = test::character().database();
  for (Side side : {Side::Left, Side::Right}) {
    const ArmChain arm = arm_chain(db.skeleton, test::character().joints(), side, clips_of(db));
    CHECK(db.skeleton.joints[arm.elbow].name == (side == Side::Left ? "LeftForeArm" : "RightForeArm"));
    CHECK(arm.upper == Approx(0.30).margin(0.02));
    CHECK(arm.lower == Approx(0.21).margin(0.02));
    CHECK(std::abs(arm.hinge.dot(arm.lower_dir)) < 1e-9);
  }
}

// As OMPL's planner tests: many random problems, a statistical bar (here every one).
TEST_CASE("arm IK round trip on 1000 random reachable targets") {
  const Database& db = test::character().database();
  const Skeleton& s = db.skeleton;
  Random rng(11);
  int solved = 0;
  const int trials = 1000;
  for (int t = 0; t < trials; ++t) {
    const Side side = t % 2 ? Side::Left : Side::Right;
    const ArmChain arm = arm_chain(s, test::character().joints(), side, clips_of(db));
    // A pose of the database, with a random arm configuration inside the limits.
    const Clip& clip = db.clips[t % db.clips.size()];
    const int frame = rng.below(clip.motion.frames());
    std::vector<Quat> pose(clip.motion.pose(frame), clip.motion.pose(frame) + s.size());
    pose[arm.shoulder] = random_rotation(rng, 2.0);
    pose[arm.elbow] = Quat(Eigen::AngleAxisd(deg_to_rad(5 + 140 * rng.uniform()), arm.hinge));
    pose[arm.wrist] = random_rotation(rng, 1.2);
    std::vector<Vec3> p(s.size());
    std::vector<Quat> w(s.size()), scratch;
    const Vec3 root = clip.motion.root_positions[frame];
    forward_kinematics(s, root, pose.data(), p.data(), w.data());
    const Vec3 target = p[arm.wrist];
    const Quat orientation = w[arm.wrist];
    // Solve from the clip's own arm pose.
    std::vector<Quat> start(clip.motion.pose(frame), clip.motion.pose(frame) + s.size());
    const ArmIkResult r = solve_arm_ik_search(s, arm, root, start.data(), target, orientation, scratch);
    if (r.status != IkStatus::Ok) continue;
    set_arm_pose(arm, r, start.data());
    forward_kinematics(s, root, start.data(), p.data(), w.data());
    const double position_error = (p[arm.wrist] - target).norm();
    const double orientation_error = w[arm.wrist].angularDistance(orientation);
    CHECK(position_error < 1e-3);
    CHECK(orientation_error < deg_to_rad(0.5));
    solved += position_error < 1e-3 && orientation_error < deg_to_rad(0.5);
  }
  CHECK(solved == trials);
}

TEST_CASE("arm IK: unreachable targets are reported as such") {
  const Database& db = test::character().database();
  const Skeleton& s = db.skeleton;
  const ArmChain arm = arm_chain(s, test::character().joints(), Side::Right, clips_of(db));
  const Motion& m = db.clips[0].motion;
  std::vector<Vec3> p(s.size());
  std::vector<Quat> w(s.size());
  std::vector<Quat> scratch;
  forward_kinematics(s, m.root_positions[0], m.pose(0), p.data(), w.data());
  const Vec3 shoulder = p[arm.shoulder];
  for (double reach : {0.6, 1.0, 3.0}) {
    const ArmIkResult r = solve_arm_ik_search(s, arm, m.root_positions[0], m.pose(0), shoulder + Vec3(0, 0, reach),
                                              Quat::Identity(), scratch);
    CHECK(r.status == IkStatus::Unreachable);
  }
  // Too close to the shoulder for the two bones.
  CHECK(solve_arm_ik(s, arm, m.root_positions[0], m.pose(0), shoulder + Vec3(0.01, 0, 0), Quat::Identity(), 0).status ==
        IkStatus::Unreachable);
}

TEST_CASE("arm IK: the swivel search avoids what collides and says so when nothing fits") {
  const Database& db = test::character().database();
  const Skeleton& s = db.skeleton;
  ArmChain arm = arm_chain(s, test::character().joints(), Side::Right, clips_of(db));
  arm.max_wrist_deviation = kPi;  // the hand's orientation is not the point here
  const Motion& m = db.clips[0].motion;
  std::vector<Vec3> p(s.size());
  std::vector<Quat> w(s.size()), scratch;
  forward_kinematics(s, m.root_positions[0], m.pose(0), p.data(), w.data());
  const Vec3 target = p[arm.shoulder] + Vec3(0, -0.1, 0.35);
  // "Collides" whenever the elbow is below the shoulder-wrist line: the search must lift it.
  auto elbow_low = [&](const Quat* pose) {
    std::vector<Vec3> q(s.size());
    std::vector<Quat> qw(s.size());
    forward_kinematics(s, m.root_positions[0], pose, q.data(), qw.data());
    const Vec3 mid = 0.5 * (q[arm.shoulder] + q[arm.wrist]);
    return q[arm.elbow].y() < mid.y() + 0.02;
  };
  const ArmIkResult r =
      solve_arm_ik_search(s, arm, m.root_positions[0], m.pose(0), target, w[arm.wrist], scratch, elbow_low);
  REQUIRE(r.status == IkStatus::Ok);
  CHECK(std::abs(r.swivel) > deg_to_rad(60));
  const ArmIkResult none = solve_arm_ik_search(s, arm, m.root_positions[0], m.pose(0), target, w[arm.wrist], scratch,
                                               [](const Quat*) { return true; });
  CHECK(none.status == IkStatus::Collision);
}
