#include "modus/viz/graph_plots.hpp"

#include <catch2/catch.hpp>

#include "test_support.hpp"

using namespace modus;

namespace {
int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("graph plots: the deformation fan, the foot drift and the graph, as SVG documents") {
  const CharacterLibrary& c = test::character();
  const GraphPlots p = make_graph_plots(c.database(), c.graph());
  for (const std::string* svg : {&p.deformation_fan, &p.foot_drift, &p.graph}) {
    CHECK(svg->rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
    CHECK(svg->find("</svg>") != std::string::npos);
  }
  CHECK(count(p.deformation_fan, "<polyline") >= 5);  // the original and its deformations
  CHECK(count(p.graph, "<circle") >= static_cast<int>(c.graph().nodes.size()));
}
