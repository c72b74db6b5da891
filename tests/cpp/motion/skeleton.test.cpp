#include "modus/motion/skeleton.hpp"

#include <catch2/catch.hpp>

#include "modus/io/bvh.hpp"
#include "modus/io/motion_import.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {

Skeleton chain() {
  // root -> a (1 m up) -> b (0.5 m along +X)
  Skeleton s;
  s.joints.push_back({"root", -1, Vec3::Zero()});
  s.joints.push_back({"a", 0, Vec3(0, 1, 0)});
  s.joints.push_back({"b", 1, Vec3(0.5, 0, 0)});
  return s;
}

Quat about(const Vec3& axis, double degrees) { return Quat(Eigen::AngleAxisd(deg_to_rad(degrees), axis)); }

}  // namespace

TEST_CASE("fk: rest pose adds offsets") {
  const Skeleton s = chain();
  const Quat r[3] = {Quat::Identity(), Quat::Identity(), Quat::Identity()};
  Vec3 p[3];
  Quat w[3];
  forward_kinematics(s, Vec3(1, 2, 3), r, p, w);
  CHECK((p[0] - Vec3(1, 2, 3)).norm() < 1e-12);
  CHECK((p[1] - Vec3(1, 3, 3)).norm() < 1e-12);
  CHECK((p[2] - Vec3(1.5, 3, 3)).norm() < 1e-12);
}

TEST_CASE("fk: hand-computed rotated poses") {
  const Skeleton s = chain();
  Vec3 p[3];
  Quat w[3];
  SECTION("root turned 90 degrees about +Z moves the chain to -X") {
    const Quat r[3] = {about(Vec3::UnitZ(), 90), Quat::Identity(), Quat::Identity()};
    forward_kinematics(s, Vec3::Zero(), r, p, w);
    CHECK((p[1] - Vec3(-1, 0, 0)).norm() < 1e-12);
    CHECK((p[2] - Vec3(-1, 0.5, 0)).norm() < 1e-12);
  }
  SECTION("a turned 90 degrees about +Y points b to -Z") {
    const Quat r[3] = {Quat::Identity(), about(Vec3::UnitY(), 90), Quat::Identity()};
    forward_kinematics(s, Vec3::Zero(), r, p, w);
    CHECK((p[2] - Vec3(0, 1, -0.5)).norm() < 1e-12);
  }
  SECTION("rotations compose down the chain") {
    const Quat r[3] = {about(Vec3::UnitY(), 90), about(Vec3::UnitY(), 90), Quat::Identity()};
    forward_kinematics(s, Vec3::Zero(), r, p, w);
    CHECK((p[2] - Vec3(-0.5, 1, 0)).norm() < 1e-12);
  }
}

TEST_CASE("fk: BVH channel order is respected") {
  // ZYX applies Z first in the product R = Rz Ry Rx; XYZ gives R = Rx Ry Rz.
  const double angles[3] = {90, 90, 0};
  const Quat zyx = euler_to_quat({Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}, angles);
  const Quat xyz = euler_to_quat({Channel::Xrotation, Channel::Yrotation, Channel::Zrotation}, angles);
  // Rz(90) Ry(90) on +X: Ry(90) x = -z; Rz(90) (-z) = -z.
  CHECK((zyx * Vec3::UnitX() - Vec3(0, 0, -1)).norm() < 1e-12);
  // Rx(90) Ry(90) on +X: Ry(90) x = -z; Rx(90) (-z) = +y.
  CHECK((xyz * Vec3::UnitX() - Vec3(0, 1, 0)).norm() < 1e-12);
}

TEST_CASE("skeleton: joints are found by name") {
  const BvhFile f = parse_bvh(test::read_text(test::repo_path("tests/fixtures/tiny.bvh")), "tiny.bvh");
  CHECK(f.skeleton.find("Head") == 2);
  CHECK(f.skeleton.find("Nope") == -1);
}
