#include "modus/io/bvh.hpp"

#include <catch2/catch.hpp>

#include "modus/core/input_error.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {

std::string tiny() { return test::read_text(test::repo_path("tests/fixtures/tiny.bvh")); }

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

std::string parse_error(const std::string& text) {
  return test::input_error_of([&] { parse_bvh(text, "bad.bvh"); });
}

}  // namespace

TEST_CASE("bvh: reads hierarchy, channels and frames") {
  const BvhFile f = parse_bvh(tiny(), "tiny.bvh");
  REQUIRE(f.skeleton.size() == 4);
  CHECK(f.skeleton.joints[1].name == "Spine");
  CHECK(f.skeleton.joints[2].parent == 1);
  CHECK(f.skeleton.joints[3].parent == 0);
  CHECK(f.skeleton.joints[2].has_end_site);
  CHECK(f.skeleton.joints[2].end_site.y() == Approx(3));
  CHECK(f.channels[2][0] == Channel::Xrotation);
  CHECK(f.channel_count() == 15);
  CHECK(f.frames == 4);
  CHECK(f.frame_time == Approx(0.0083333));
  CHECK(f.values[15 + 6] == Approx(5.0));
  CHECK(f.values[15 * 3 + 14] == Approx(-13));
}

TEST_CASE("bvh: write then read gives the same file") {
  const BvhFile a = parse_bvh(tiny(), "tiny.bvh");
  const BvhFile b = parse_bvh(write_bvh(a), "written.bvh");
  REQUIRE(b.skeleton.size() == a.skeleton.size());
  for (int i = 0; i < a.skeleton.size(); ++i) {
    CHECK(b.skeleton.joints[i].name == a.skeleton.joints[i].name);
    CHECK(b.skeleton.joints[i].parent == a.skeleton.joints[i].parent);
    CHECK((b.skeleton.joints[i].offset - a.skeleton.joints[i].offset).norm() < 1e-9);
    CHECK(b.channels[i] == a.channels[i]);
  }
  REQUIRE(b.values.size() == a.values.size());
  for (size_t i = 0; i < a.values.size(); ++i) CHECK(b.values[i] == Approx(a.values[i]));
}

TEST_CASE("bvh: malformed files name the file and line") {
  const std::string ok = tiny();
  SECTION("truncated motion") {
    const std::string t = ok.substr(0, ok.rfind("3 18 6"));
    CHECK_THAT(parse_error(t), Catch::Contains("bad.bvh:") && Catch::Contains("truncated"));
  }
  SECTION("truncated hierarchy") {
    CHECK_THAT(parse_error(ok.substr(0, ok.find("JOINT Head"))), Catch::Contains("unexpected end of file"));
  }
  SECTION("wrong channel count on a line") {
    CHECK_THAT(parse_error(replace(ok, "2 17.5 4 11 21 31 6 0 0 80 0 0 3 0 -14", "2 17.5 4 11 21 31 6 0 0 80 0 0 3 0")),
               Catch::Contains("bad.bvh:35") && Catch::Contains("has 14 values") && Catch::Contains("15 channels"));
  }
  SECTION("not a number") {
    CHECK_THAT(parse_error(replace(ok, "2 17.5 4", "2 abc 4")),
               Catch::Contains("bad.bvh:35") && Catch::Contains("'abc'"));
  }
  SECTION("NaN and infinity") {
    CHECK_THAT(parse_error(replace(ok, "2 17.5 4", "2 nan 4")),
               Catch::Contains("bad.bvh:35") && Catch::Contains("finite"));
    CHECK_THAT(parse_error(replace(ok, "2 17.5 4", "2 inf 4")), Catch::Contains("finite"));
  }
  SECTION("unknown keyword") {
    CHECK_THAT(parse_error(replace(ok, "JOINT LeftLeg", "BONE LeftLeg")),
               Catch::Contains("bad.bvh:20") && Catch::Contains("unknown keyword 'BONE'"));
  }
  SECTION("unknown channel") {
    CHECK_THAT(parse_error(replace(ok, "Xposition", "Wposition")), Catch::Contains("bad.bvh:5"));
  }
  SECTION("more frames than declared") {
    CHECK_THAT(parse_error(ok + "4 1 1 1 1 1 1 1 1 1 1 1 1 1 1\n"), Catch::Contains("more frames"));
  }
  SECTION("bad offset") {
    CHECK_THAT(parse_error(replace(ok, "OFFSET 0 10 0", "OFFSET 0 x 0")), Catch::Contains("bad.bvh:8"));
  }
  SECTION("empty file") { CHECK_THAT(parse_error(""), Catch::Contains("bad.bvh")); }
}
