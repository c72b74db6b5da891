#include "modus/body/self_collision.hpp"

#include <catch2/catch.hpp>

#include "modus/body/arm_ik.hpp"
#include "modus/core/random.hpp"
#include "test_support.hpp"

using namespace modus;

TEST_CASE("self-collision: arms against torso and legs, none in the database's own motion") {
  const PlanningSession& s = test::default_session();
  const Skeleton& sk = s.character().database().skeleton;
  const std::vector<CapsulePair> pairs = self_collision_pairs(sk, s.character().joints(), s.character().body());
  CHECK(pairs.size() >= 8);
  for (const CapsulePair& p : pairs) {
    const std::string arm = sk.joints[s.character().body().capsules[p.a].joint_a].name;
    CHECK((arm.find("Arm") != std::string::npos || arm.find("Hand") != std::string::npos));
  }
  std::vector<Vec3> wp(sk.size()), points;
  std::vector<Quat> wr(sk.size());
  int frames = 0, hits = 0;
  for (const Clip& c : s.character().database().clips)
    for (int f = 0; f < c.motion.frames(); ++f, ++frames) {
      forward_kinematics(sk, c.motion.root_positions[f], c.motion.pose(f), wp.data(), wr.data());
      capsule_points(sk, s.character().body(), wp.data(), wr.data(), points);
      hits += self_collision(s.character().body(), pairs, points) >= 0;
    }
  CHECK(frames > 1000);
  CHECK(hits == 0);
}

TEST_CASE("self-collision: a forearm folded into the belly is found") {
  const PlanningSession& s = test::default_session();
  const Skeleton& sk = s.character().database().skeleton;
  const Motion& m = s.character().database().clips[0].motion;
  const ArmChain arm = arm_chain(sk, s.character().joints(), Side::Right);
  std::vector<Vec3> wp(sk.size()), points;
  std::vector<Quat> wr(sk.size());
  forward_kinematics(sk, m.root_positions[0], m.pose(0), wp.data(), wr.data());
  // The wrist put at the navel, just in front of the spine: the forearm must cross the torso.
  const Vec3 navel = wp[sk.find("Spine")] + Vec3(0.0, 0.0, 0.0);
  std::vector<Quat> pose(m.pose(0), m.pose(0) + sk.size());
  const ArmIkResult ik = solve_arm_ik(sk, arm, m.root_positions[0], pose.data(), navel, wr[arm.wrist], 0.0);
  REQUIRE(ik.status != IkStatus::Unreachable);
  set_arm_pose(arm, ik, pose.data());
  forward_kinematics(sk, m.root_positions[0], pose.data(), wp.data(), wr.data());
  capsule_points(sk, s.character().body(), wp.data(), wr.data(), points);
  CHECK(self_collision(s.character().body(), self_collision_pairs(sk, s.character().joints(), s.character().body()),
                       points) >= 0);
}

TEST_CASE("segment distance agrees with sampling") {
  Random rng(3);
  for (int t = 0; t < 300; ++t) {
    auto p = [&] { return Vec3(rng.uniform(), rng.uniform(), rng.uniform()); };
    const Vec3 a = p(), b = p(), c = p(), d = p();
    double best = 1e300;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j)
        best = std::min(best, ((a + (i / 200.0) * (b - a)) - (c + (j / 200.0) * (d - c))).norm());
    const double exact = segment_distance(a, b, c, d);
    CHECK(exact <= best + 1e-12);
    CHECK(best - exact < 5e-3);
  }
}
