#include "modus/io/graph_file.hpp"

#include <catch2/catch.hpp>

#include "modus/core/input_error.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {

void require_same_track(const SegmentTrack& a, const SegmentTrack& b) {
  REQUIRE(a.root.size() == b.root.size());
  for (size_t i = 0; i < a.root.size(); ++i) {
    CHECK(a.root[i].x == b.root[i].x);
    CHECK(a.root[i].z == b.root[i].z);
    CHECK(a.root[i].heading == b.root[i].heading);
  }
  REQUIRE(a.points.size() == b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) CHECK(a.points[i] == b.points[i]);
  CHECK(a.length == b.length);
}

}  // namespace

TEST_CASE("graph file: save then load gives an identical graph") {
  const PlanningSession& s = test::default_session();
  const MotionGraph& g = s.character().graph();
  const std::vector<uint8_t> bytes = save_graph(g, s.character().database());
  const MotionGraph h = load_graph(bytes, "g.bin", s.character().database(), s.character().body());
  REQUIRE(h.nodes.size() == g.nodes.size());
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    CHECK(h.nodes[i].clip == g.nodes[i].clip);
    CHECK(h.nodes[i].frame == g.nodes[i].frame);
    CHECK(h.nodes[i].side == g.nodes[i].side);
  }
  REQUIRE(h.edges.size() == g.edges.size());
  for (size_t i = 0; i < g.edges.size(); ++i) {
    CHECK(h.edges[i].from == g.edges[i].from);
    CHECK(h.edges[i].to == g.edges[i].to);
    CHECK(h.edges[i].segment == g.edges[i].segment);
    CHECK(h.edges[i].transition_cost == g.edges[i].transition_cost);
    CHECK(h.edges[i].entry.x == g.edges[i].entry.x);
    CHECK(h.edges[i].entry.z == g.edges[i].entry.z);
  }
  CHECK(h.out_edges == g.out_edges);
  REQUIRE(h.segments.size() == g.segments.size());
  for (size_t i = 0; i < g.segments.size(); ++i) {
    CHECK(h.segments[i].first_frame == g.segments[i].first_frame);
    REQUIRE(h.segments[i].variants() == g.segments[i].variants());
    for (int v = 0; v < g.segments[i].variants(); ++v) {
      CHECK(h.segments[i].variant_angle_deg(v) == g.segments[i].variant_angle_deg(v));
      require_same_track(h.segments[i].variant_track(v), g.segments[i].variant_track(v));
    }
  }
  CHECK(h.params.deformation_angles_deg == g.params.deformation_angles_deg);
  CHECK(h.stats.deformations_rejected == g.stats.deformations_rejected);
  CHECK(h.feet.heel[1] == g.feet.heel[1]);
  // Saving the loaded graph gives the same bytes.
  CHECK(save_graph(h, s.character().database()) == bytes);
}

TEST_CASE("graph file: wrong files are refused with a reason") {
  const PlanningSession& s = test::default_session();
  std::vector<uint8_t> bytes = save_graph(s.character().graph(), s.character().database());
  auto error_of = [&](const std::vector<uint8_t>& b) {
    return test::input_error_of([&] { load_graph(b, "g.bin", s.character().database(), s.character().body()); });
  };
  CHECK_THAT(error_of({'n', 'o', 'p', 'e', 0, 0, 0, 0, 0, 0, 0, 0}), Catch::Contains("not a Modus graph file"));
  CHECK_THAT(error_of(std::vector<uint8_t>(bytes.begin(), bytes.begin() + bytes.size() / 2)), Catch::Contains("g.bin"));
  std::vector<uint8_t> version = bytes;
  version[8] = 99;
  CHECK_THAT(error_of(version), Catch::Contains("version 99"));
  std::vector<uint8_t> other = bytes;
  other[12] ^= 1;  // the fingerprint
  CHECK_THAT(error_of(other), Catch::Contains("other motion data"));
  std::vector<uint8_t> longer = bytes;
  longer.push_back(0);
  CHECK_THAT(error_of(longer), Catch::Contains("trailing"));
}
