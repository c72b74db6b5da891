#include "modus/character/character_library.hpp"

#include <chrono>

namespace modus {

std::shared_ptr<const CharacterLibrary> CharacterLibrary::build(Database database, const GraphParams& params) {
  return with_graph(std::move(database), [&params](const Database& db, const JointMap& joints, const BodyModel& body) {
    return build_motion_graph(db, body, joints.feet(), params);
  });
}

std::shared_ptr<const CharacterLibrary> CharacterLibrary::with_graph(Database database, const GraphMaker& make) {
  return std::shared_ptr<const CharacterLibrary>(new CharacterLibrary(std::move(database), make));
}

CharacterLibrary::CharacterLibrary(Database database, const GraphMaker& make) : database_(std::move(database)) {
  const auto t0 = std::chrono::steady_clock::now();
  const Skeleton& s = database_.skeleton;
  joints_ = JointMap(s);
  body_ = make_body_model(s, joints_);
  graph_ = make(database_, joints_, body_);
  std::vector<const Motion*> clips;
  for (const Clip& c : database_.clips) clips.push_back(&c.motion);
  meter_ = make_foot_slide_meter(s, graph_.feet, clips);
  manipulation_ = std::make_unique<ManipulationBody>(s, joints_, body_, clips);
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  SlideTally tally;
  for (const Clip& c : database_.clips) tally_foot_slide(s, meter_, c.motion, 0, c.motion.frames() - 1, tally);
  source_slide_mps_ = tally.mps();
}

}  // namespace modus
