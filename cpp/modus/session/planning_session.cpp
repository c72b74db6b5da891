#include "modus/session/planning_session.hpp"

#include <limits>
#include <stdexcept>

#include "modus/io/graph_file.hpp"
#include "modus/skills/builtin_skills.hpp"
#include "modus/skills/locomotion_skill.hpp"

namespace modus {

PlanningSession::PlanningSession() : task_(locomotion_task()), registry_(builtin_skills()) {}

void PlanningSession::add_clip(const std::string& name, const std::string& label, const std::string& bvh_text,
                               const ImportOptions& options) {
  run_.reset();
  add_bvh_clip(clips_, name, label, bvh_text, options);
}

void PlanningSession::clear_clips() {
  run_.reset();
  clips_ = Database{};
}

double PlanningSession::build_graph(const GraphParams& params) {
  run_.reset();
  character_ = CharacterLibrary::build(clips_, params);
  return character_->build_ms();
}

double PlanningSession::load_graph(const std::vector<uint8_t>& bytes, const std::string& source) {
  run_.reset();
  character_ = CharacterLibrary::with_graph(clips_, [&](const Database& db, const JointMap&, const BodyModel& body) {
    return modus::load_graph(bytes, source, db, body);
  });
  return character_->build_ms();
}

const CharacterLibrary& PlanningSession::character() const {
  if (!character_) throw std::logic_error("no motion graph: load clips and build the graph first");
  return *character_;
}

void PlanningSession::set_scene(const Scene& scene) {
  run_.reset();
  scene_ = scene;
  has_scene_ = true;
}

void PlanningSession::set_task(const Task& task) {
  run_.reset();
  task_ = task;
}

void PlanningSession::register_skill(const std::string& name, SkillFactory make) {
  run_.reset();
  registry_.add(name, std::move(make));
}

const PlanReport& PlanningSession::plan(PlanRequest request) {
  begin_plan(std::move(request));
  continue_plan(std::numeric_limits<double>::infinity());
  return report_;
}

void PlanningSession::begin_plan(PlanRequest request) {
  if (!has_graph()) throw std::logic_error("no motion graph: load clips and build the graph first");
  if (!has_scene_) throw std::logic_error("no scene set");
  run_.reset();
  report_ = PlanReport{};
  run_ = std::make_unique<PlanRun>(character_, scene_, task_, registry_, std::move(request));
}

bool PlanningSession::continue_plan(double slice_ms) {
  if (!run_) return true;
  if (!run_->run(slice_ms)) return false;
  report_ = run_->report();
  run_.reset();
  return true;
}

void PlanningSession::cancel_plan() {
  if (run_) run_->cancel();
}

PlanProgress PlanningSession::plan_progress() const { return run_ ? run_->progress() : PlanProgress{}; }

}  // namespace modus
