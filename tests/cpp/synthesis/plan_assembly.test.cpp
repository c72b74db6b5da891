// A plan's motion assembled: the appended steps' frames one after another from the start,
// the superimposed ones laid on the step before them, each frame's mode.
#include "modus/synthesis/plan_assembly.hpp"

#include <catch2/catch.hpp>

#include "test_support.hpp"

using namespace modus;

TEST_CASE("assembly: frames from the appended steps, layers on the step they were planned on, modes per frame") {
  const auto character = test::default_session().character_library();
  const SceneFile door = test::load_scene("door");
  PlanRun run(character, door.scene, *door.task, builtin_skills(), test::request_for(door, 2));
  while (!run.run(1e9)) {
  }
  const PlanResult& r = run.result();
  REQUIRE(r.success);
  const AssembledPlan a = run.assemble();
  int appended = 0;
  for (const PlanStep& step : r.steps)
    if (!step.superimposed) appended += step.frames;
  REQUIRE(a.layered.motion.frames() == 1 + appended);
  CHECK(a.step_of_frame.front() == -1);
  CHECK(a.layered.motion.ground(0).x == Approx(r.start.x).margin(1e-12));
  for (int f = 1; f < a.layered.motion.frames(); ++f) {
    const int s = a.step_of_frame[f];
    REQUIRE(s >= 0);
    CHECK_FALSE(r.steps[s].superimposed);
    CHECK(a.step_of_frame[f] >= a.step_of_frame[f - 1]);
  }
  // A superimposed step (the reach) gives its mode to the frames of the step it lies on.
  for (size_t s = 1; s < r.steps.size(); ++s) {
    if (!r.steps[s].superimposed) continue;
    for (int f = 1; f < a.layered.motion.frames(); ++f)
      if (a.step_of_frame[f] == static_cast<int>(s) - 1) CHECK(a.frame_modes[f] == r.steps[s].mode);
  }
  // The door's track and the hand's contact, one value per frame.
  REQUIRE(a.layered.door_angles.size() == 1);
  CHECK(static_cast<int>(a.layered.door_angles[0].size()) == a.layered.motion.frames());
  CHECK(static_cast<int>(a.layered.contact.size()) == a.layered.motion.frames());
  CHECK(*std::max_element(a.layered.door_angles[0].begin(), a.layered.door_angles[0].end()) > 0.1);
}
