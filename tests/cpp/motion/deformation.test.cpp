#include "modus/motion/deformation.hpp"

#include <catch2/catch.hpp>

#include "modus/graph/motion_graph.hpp"
#include "test_support.hpp"

using namespace modus;

TEST_CASE("deformation: zero leaves the frames, small angles fan the path out") {
  const PlanningSession& s = test::default_session();
  const MotionGraph& g = s.character().graph();
  const Segment& seg = g.segments[0];
  const Motion& clip = s.character().database().clips[seg.clip].motion;
  const Motion same = deform_segment(clip, seg.first_frame, seg.last_frame, 0.0);
  REQUIRE(same.frames() == seg.last_frame - seg.first_frame + 1);
  for (int f = 0; f < same.frames(); ++f)
    CHECK((same.root_positions[f] - clip.root_positions[seg.first_frame + f]).norm() == 0.0);

  const Motion left = deform_segment(clip, seg.first_frame, seg.last_frame, deg_to_rad(0.2));
  const Motion right = deform_segment(clip, seg.first_frame, seg.last_frame, deg_to_rad(-0.2));
  const int n = same.frames();
  // The first frame stays, the end moves sideways to opposite sides, the step length stays.
  CHECK((left.root_positions[0] - same.root_positions[0]).norm() == 0.0);
  const GroundPose origin = same.ground(0);
  const GroundPose l = origin.relative(left.ground(n - 1)), r = origin.relative(right.ground(n - 1)),
                   o = origin.relative(same.ground(n - 1));
  CHECK((l.x - o.x) * (r.x - o.x) < 0.0);
  CHECK(std::abs(l.x - o.x) > 0.005);
  CHECK(wrap_angle(l.heading - o.heading) == Approx(deg_to_rad(0.2)).margin(1e-9));
  const double length = (same.root_positions[n - 1] - same.root_positions[0]).norm();
  CHECK((left.root_positions[n - 1] - left.root_positions[0]).norm() == Approx(length).epsilon(0.01));
}

TEST_CASE("deformation: quality grows with the angle") {
  const PlanningSession& s = test::default_session();
  const MotionGraph& g = s.character().graph();
  for (const Segment& seg : g.segments) {
    const Motion& clip = s.character().database().clips[seg.clip].motion;
    const Motion original = deform_segment(clip, seg.first_frame, seg.last_frame, 0.0);
    double previous = 0.0;
    CHECK(deformation_quality(s.character().database().skeleton, g.feet, original, original) == 0.0);
    for (double deg : {0.05, 0.1, 0.2, 0.4, 0.8}) {
      for (double sign : {-1.0, 1.0}) {
        const double q =
            deformation_quality(s.character().database().skeleton, g.feet, original,
                                deform_segment(clip, seg.first_frame, seg.last_frame, deg_to_rad(sign * deg)));
        CHECK(q > previous);
      }
      previous = deformation_quality(s.character().database().skeleton, g.feet, original,
                                     deform_segment(clip, seg.first_frame, seg.last_frame, deg_to_rad(deg)));
    }
  }
}

TEST_CASE("deformation: every kept deformation is under the quality threshold, most are kept") {
  const MotionGraph& g = test::character().graph();
  int kept = 0;
  for (const Segment& seg : g.segments)
    for (const SegmentDeformation& d : seg.deformations) {
      kept++;
      CHECK(d.quality_m2 <= g.params.deformation_quality_max_m2);
      CHECK(d.quality_m2 > 0.0);
      CHECK(d.track.root.size() == seg.track.root.size());
    }
  CHECK(kept == g.stats.deformations_kept);
  CHECK(kept + g.stats.deformations_rejected ==
        static_cast<int>(g.segments.size() * g.params.deformation_angles_deg.size()));
  CHECK(kept >= 0.8 * (kept + g.stats.deformations_rejected));
}

TEST_CASE("deformation: a tight threshold rejects more") {
  const PlanningSession& s = test::default_session();
  GraphParams tight = s.character().graph().params;
  tight.deformation_quality_max_m2 = 1e-5;
  const MotionGraph g =
      build_motion_graph(s.character().database(), s.character().body(), s.character().joints().feet(), tight);
  CHECK(g.stats.deformations_rejected > s.character().graph().stats.deformations_rejected);
}
