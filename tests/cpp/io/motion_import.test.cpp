#include "modus/io/motion_import.hpp"

#include <catch2/catch.hpp>

#include "modus/core/input_error.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {
BvhFile tiny() {
  return parse_bvh(modus::test::read_text(modus::test::repo_path("tests/fixtures/tiny.bvh")), "tiny.bvh");
}
}  // namespace

TEST_CASE("import: the cgspeed reference frame is dropped, units become metres") {
  ImportOptions o;
  o.unit_m = 0.056444;
  o.fps = 120;
  const ImportedMotion m = import_bvh(tiny(), o, "tiny.bvh");
  CHECK(m.dropped_reference_frame);
  REQUIRE(m.motion.frames() == 3);
  CHECK(m.motion.root_positions[0].x() == Approx(1 * 0.056444));
  CHECK(m.motion.root_positions[0].y() == Approx(17 * 0.056444));
  CHECK(m.skeleton.joints[1].offset.y() == Approx(10 * 0.056444));
  CHECK(m.skeleton.joints[2].end_site.y() == Approx(3 * 0.056444));
  // Head has XYZ order with 90 degrees about X: +Y turns to +Z.
  CHECK((m.motion.pose(0)[2] * Vec3::UnitY() - Vec3::UnitZ()).norm() < 1e-9);
}

TEST_CASE("import: the unit is guessed from the skeleton's height") {
  // The fixture's skeleton is 34 units tall: CMU units (1.9 m) fit best.
  ImportOptions o;
  CHECK(import_bvh(tiny(), o, "tiny.bvh").unit_m == Approx(0.056444));
}

TEST_CASE("import: 120 Hz is resampled to 60 Hz") {
  const BvhFile f = parse_bvh(test::read_text(test::repo_path("data/mocap/cmu69/69_01.bvh")), "69_01.bvh");
  ImportOptions o;
  const ImportedMotion m = import_bvh(f, o, "69_01.bvh");
  CHECK(m.motion.fps == 60.0);
  CHECK(m.motion.frames() == (f.frames - 1 + 1) / 2);
  CHECK(m.unit_m == Approx(0.056444));
  // Frame k at 60 Hz is file frame 1 + 2k.
  ImportOptions raw = o;
  raw.fps = 120;
  const ImportedMotion r = import_bvh(f, raw, "69_01.bvh");
  CHECK((m.motion.root_positions[10] - r.motion.root_positions[20]).norm() < 1e-12);
  // Hips stand about a metre above the floor.
  CHECK(m.motion.root_positions[0].y() == Approx(1.0).margin(0.1));
}

TEST_CASE("import: a zero glitch frame does not pass silently") {
  BvhFile f = tiny();
  for (int c = 0; c < f.channel_count(); ++c) f.values[2 * f.channel_count() + c] = 0.0;
  ImportOptions o;
  o.fps = 120;
  const ImportedMotion m = import_bvh(f, o, "glitch.bvh");
  REQUIRE(m.warnings.size() == 1);
  CHECK_THAT(m.warnings[0], Catch::Contains("glitch.bvh:") && Catch::Contains("frame 2"));
  // Repaired: halfway between its neighbours.
  CHECK(m.motion.root_positions[1].x() == Approx(0.5 * (1 + 3) * m.unit_m));
}

TEST_CASE("import: general resampling interpolates") {
  BvhFile f = tiny();
  f.frame_time = 0.01;  // 100 Hz to 60 Hz: not a whole ratio
  ImportOptions o;
  o.unit_m = 1.0;
  const ImportedMotion m = import_bvh(f, o, "tiny.bvh");
  REQUIRE(m.motion.frames() == 2);  // 0.02 s of motion at 60 Hz
  CHECK(m.motion.root_positions[1].x() == Approx(1 + 100.0 / 60.0));
}

TEST_CASE("import: position channels below the root are refused") {
  BvhFile f = tiny();
  f.channels[1][0] = Channel::Xposition;
  CHECK_THROWS_AS(import_bvh(f, {}, "x.bvh"), InputError);
}

TEST_CASE("import: export then import gives the same motion") {
  ImportOptions o;
  o.unit_m = 0.056444;
  o.fps = 120;
  const ImportedMotion a = import_bvh(tiny(), o, "tiny.bvh");
  const BvhFile written = parse_bvh(write_bvh(export_bvh(a.skeleton, a.motion)), "out.bvh");
  ImportOptions back;
  back.unit_m = 1.0;
  back.first_frame = 0;
  back.fps = 120;
  const ImportedMotion b = import_bvh(written, back, "out.bvh");
  REQUIRE(b.motion.frames() == a.motion.frames());
  for (int f = 0; f < a.motion.frames(); ++f) {
    CHECK((a.motion.root_positions[f] - b.motion.root_positions[f]).norm() < 1e-6);
    for (int j = 0; j < a.motion.joint_count; ++j)
      CHECK(a.motion.pose(f)[j].angularDistance(b.motion.pose(f)[j]) < 1e-6);
  }
}
