// Shared by the tests: reading files of the repository and the default database.
#pragma once

#include <catch2/catch.hpp>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "modus/core/input_error.hpp"
#include "modus/io/manifest_json.hpp"
#include "modus/io/scene_json.hpp"
#include "modus/session/planning_session.hpp"

namespace modus::test {

// The message of the InputError that `call` throws; fails the test when it throws none.
template <class Call>
std::string input_error_of(Call call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError for bad input");
  return "";
}

inline std::string repo_path(const std::string& relative) { return std::string(MODUS_SOURCE_DIR) + "/" + relative; }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A new session holding the default database (assets/mocap/cmu69.json), graph built.
inline std::unique_ptr<PlanningSession> make_default_session() {
  auto s = std::make_unique<PlanningSession>();
  const Manifest m = parse_manifest_json(read_text(repo_path("assets/mocap/cmu69.json")), "cmu69.json");
  for (const ManifestClip& c : m.clips) {
    ImportOptions o;
    o.unit_m = m.unit_m;
    o.first_frame = c.first_frame;
    o.last_frame = c.last_frame;
    s->add_clip(c.file, c.label, read_text(repo_path(m.data_dir + "/" + c.file)), o);
  }
  s->build_graph();
  return s;
}

// The default session shared by the tests, built once.
inline PlanningSession& default_session() {
  static const std::unique_ptr<PlanningSession> session = make_default_session();
  return *session;
}

inline Scene load_scene(const std::string& name) {
  const std::string path = repo_path("assets/scenes/" + name + ".json");
  return parse_scene_json(read_text(path), path);
}

}  // namespace modus::test
