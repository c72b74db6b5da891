// Shared by the tests: reading files of the repository, the default database and its
// character library, the shipped scenes.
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
#include "modus/skills/builtin_skills.hpp"
#include "modus/skills/locomotion_skill.hpp"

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

// The default database's character library.
inline const CharacterLibrary& character() { return default_session().character(); }

// A shipped scene file (assets/scenes/NAME.json), its task checked against the built-in skills.
inline SceneFile load_scene(const std::string& name) {
  const std::string path = repo_path("assets/scenes/" + name + ".json");
  return read_scene_file(read_text(path), path, builtin_skills().names());
}

// Scene JSON text read as a scene file, its task checked against the built-in skills.
inline SceneFile parse_scene(const std::string& text, const std::string& source) {
  return read_scene_file(text, source, builtin_skills().names());
}

// Puts a scene file's scene and task (locomotion only when it has none) into a session.
inline void use_scene(PlanningSession& s, const SceneFile& file) {
  s.set_scene(file.scene);
  s.set_task(file.task.value_or(locomotion_task()));
}

// A request for a scene file's own start and goal, with a seed.
inline PlanRequest request_for(const SceneFile& file, uint64_t seed = 1) {
  PlanRequest r;
  r.query = file.query;
  r.seed = seed;
  return r;
}

// What skills made by a test (not by a plan run) need: the world's states, the parameters and
// the random stream of one plan.
struct SkillSetup {
  explicit SkillSetup(const Scene& s, uint64_t seed = 1) : scene(s), worlds(scene), rng(seed ^ 0x5eedULL) {}
  SkillContext context() { return {character(), scene, worlds, params, rng}; }
  Scene scene;
  WorldStates worlds;
  SkillParams params;
  Random rng;
};

}  // namespace modus::test
