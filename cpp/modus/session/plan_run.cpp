#include "modus/session/plan_run.hpp"

#include <limits>
#include <stdexcept>

#include "modus/core/input_error.hpp"

namespace modus {
namespace {

// The start state with its graph node: the query's, else the one the seed picks.
PlanQuery with_start_node(PlanQuery q, const MotionGraph& graph, uint64_t seed) {
  const int nodes = static_cast<int>(graph.nodes.size());
  if (q.start.graph_node < 0) q.start.graph_node = start_node_for_seed(graph, seed);
  if (q.start.graph_node >= nodes)
    throw InputError("query", 0,
                     "the start's graph node " + std::to_string(q.start.graph_node) + " is not in the motion graph (" +
                         std::to_string(nodes) + " nodes)");
  return q;
}

}  // namespace

PlanRun::PlanRun(std::shared_ptr<const CharacterLibrary> character, Scene scene, Task task,
                 const SkillRegistry& registry, PlanRequest request)
    : character_(std::move(character)),
      scene_(std::move(scene)),
      task_(std::move(task)),
      request_([&] {
        request.query = with_start_node(request.query, character_->graph(), request.seed);
        return std::move(request);
      }()),
      worlds_(scene_),
      skill_rng_(request_.seed ^ 0x5eedULL) {
  const SkillContext context{*character_, scene_, worlds_, request_.skills, skill_rng_};
  std::vector<std::string> made;
  for (const TaskSkill& k : task_.skills) {
    size_t i = 0;
    while (i < made.size() && made[i] != k.skill) ++i;
    if (i == made.size()) {
      skills_.push_back(registry.make(k.skill, context));
      made.push_back(k.skill);
    }
    sigma_.push_back(skills_[i].get());
  }
  search_ = std::make_unique<MultimodalSearch>(sigma_, task_, scene_, request_.query, request_.budget, request_.search,
                                               &worlds_);
}

PlanRun::~PlanRun() = default;

bool PlanRun::run(double slice_ms) { return search_->run(slice_ms); }
void PlanRun::cancel() { search_->cancel(); }
bool PlanRun::done() const { return search_->done(); }
PlanProgress PlanRun::progress() const { return search_->progress(); }
const PlanResult& PlanRun::result() const { return search_->result(); }

AssembledPlan PlanRun::assemble() const {
  if (!done()) throw std::logic_error("the plan is still searching");
  const std::vector<const Skill*> skills(sigma_.begin(), sigma_.end());
  return modus::assemble(*character_, result(), skills, task_, scene_);
}

PlanReport PlanRun::report() const {
  return evaluate(*character_, scene_, request_.query, task_, result(), assemble());
}

}  // namespace modus
