#include "modus/character/character_library.hpp"

#include <catch2/catch.hpp>

#include "modus/io/graph_file.hpp"
#include "modus/io/motion_import.hpp"
#include "test_support.hpp"

using namespace modus;

TEST_CASE("character library: built once from the clips, everything a plan needs") {
  const CharacterLibrary& c = test::character();
  CHECK(c.database().clips.size() == 6);
  CHECK(c.graph().nodes.size() > 10);
  CHECK(c.joints().scheme() == "CMU");
  CHECK(c.body().capsules.size() > 15);
  CHECK(c.fps() == 60.0);
  CHECK(c.build_ms() > 0.0);
  CHECK(c.source_foot_slide_mps() > 0.0);
  CHECK(c.foot_slide_meter().feet.heel[0] == c.joints().limbs(Side::Left).ankle);
  CHECK(&c.manipulation_body().skeleton() == &c.skeleton());
}

TEST_CASE("character library: with the graph read from a graph file it is the same character") {
  const CharacterLibrary& built = test::character();
  const std::vector<uint8_t> bytes = save_graph(built.graph(), built.database());
  const auto loaded = CharacterLibrary::with_graph(
      built.database(),
      [&](const Database& db, const JointMap&, const BodyModel& body) { return load_graph(bytes, "g.bin", db, body); });
  CHECK(save_graph(loaded->graph(), loaded->database()) == bytes);
  CHECK(loaded->source_foot_slide_mps() == built.source_foot_slide_mps());
}

TEST_CASE("character library: a skeleton the joint map cannot place is refused, naming the joints") {
  Database db;
  add_bvh_clip(db, "tiny.bvh", "tiny", test::read_text(test::repo_path("tests/fixtures/tiny.bvh")), {});
  const std::string message = test::input_error_of([&] { CharacterLibrary::build(db); });
  CHECK_THAT(message, Catch::Contains("the joint map cannot place") && Catch::Contains("left upper arm (LeftArm)"));
}
