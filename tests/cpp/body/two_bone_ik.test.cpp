#include "modus/body/two_bone_ik.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "modus/core/random.hpp"

using namespace modus;

namespace {

// pelvis -> hip -> knee -> ankle, a leg hanging down with 0.45 m and 0.42 m bones.
Skeleton leg() {
  Skeleton s;
  s.joints.push_back({"pelvis", -1, Vec3::Zero()});
  s.joints.push_back({"hip", 0, Vec3(0.1, -0.05, 0)});
  s.joints.push_back({"knee", 1, Vec3(0, -0.45, 0)});
  s.joints.push_back({"ankle", 2, Vec3(0, -0.42, 0.02)});
  return s;
}

Quat random_rotation(Random& rng, double max_angle) {
  const Vec3 axis = Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5).normalized();
  return Quat(Eigen::AngleAxisd(max_angle * rng.uniform(), axis));
}

}  // namespace

TEST_CASE("two-bone IK reaches reachable targets and keeps the end orientation") {
  const Skeleton s = leg();
  Random rng(7);
  int reached = 0;
  const int trials = 500;
  for (int t = 0; t < trials; ++t) {
    std::vector<Quat> pose(4);
    for (Quat& q : pose) q = random_rotation(rng, 0.8);
    // A target from another random pose of the same leg: reachable by construction.
    std::vector<Quat> other(4);
    for (Quat& q : other) q = random_rotation(rng, 0.8);
    other[0] = pose[0];
    std::vector<Vec3> p(4), goal(4);
    std::vector<Quat> r(4), r_before(4);
    forward_kinematics(s, Vec3::Zero(), other.data(), goal.data(), r.data());
    forward_kinematics(s, Vec3::Zero(), pose.data(), p.data(), r_before.data());
    solve_two_bone_ik(s, Vec3::Zero(), pose.data(), 3, goal[3]);
    forward_kinematics(s, Vec3::Zero(), pose.data(), p.data(), r.data());
    reached += (p[3] - goal[3]).norm() < 1e-3;
    CHECK(r[3].angularDistance(r_before[3]) < 1e-6);
    CHECK((p[1] - goal[1]).norm() < 1e-9);  // the hip does not move
  }
  CHECK(reached == trials);
}

TEST_CASE("two-bone IK stretches toward targets out of reach") {
  const Skeleton s = leg();
  std::vector<Quat> pose(4, Quat::Identity());
  std::vector<Vec3> p(4);
  std::vector<Quat> w(4);
  solve_two_bone_ik(s, Vec3::Zero(), pose.data(), 3, Vec3(0.1, -2.0, 0.3));
  forward_kinematics(s, Vec3::Zero(), pose.data(), p.data(), w.data());
  const Vec3 dir = (Vec3(0.1, -2.0, 0.3) - p[1]).normalized();
  CHECK((p[3] - p[1]).normalized().dot(dir) > 0.999);
}
