#include "ompl_direction_probe.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <map>
#include <utility>

namespace modus_bench {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Key = std::pair<double, double>;
enum Tree { Start, Goal };

Key key(const ob::State* s) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {v[0], v[1]};
}

class RecordingValidator : public ob::MotionValidator {
 public:
  RecordingValidator(const ob::SpaceInformationPtr& si, DirectionProbe& out) : ob::MotionValidator(si), out_(out) {
    known_[{0.0, 0.0}] = Start;
    known_[{1.0, 1.0}] = Goal;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Key k1 = key(s1), k2 = key(s2);
    // A wall across the middle (x = 0.5) with a gap at the top: both trees need a few tries.
    const bool ok = (k1.first < 0.5) == (k2.first < 0.5) || std::max(k1.second, k2.second) > 0.9;
    const auto a = known_.find(k1), b = known_.find(k2);
    const bool ka = a != known_.end(), kb = b != known_.end();
    if (ka && !kb) {
      (a->second == Start ? out_.start_tree_node_first : out_.goal_tree_node_first)++;
      if (ok) known_[k2] = a->second;  // RRTConnect adds the new state to that tree
    } else if (kb && !ka) {
      (b->second == Start ? out_.start_tree_node_second : out_.goal_tree_node_second)++;
      if (ok) known_[k1] = b->second;
    } else {
      out_.unclassified++;
    }
    ok ? valid_++ : invalid_++;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>&) const override {
    return checkMotion(s1, s2);
  }

 private:
  DirectionProbe& out_;
  mutable std::map<Key, Tree> known_;
};

}  // namespace

DirectionProbe probe_rrt_connect_direction() {
  DirectionProbe out;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setMotionValidator(std::make_shared<RecordingValidator>(si, out));
  si->setup();
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = start[1] = 0.0;
  goal[0] = goal[1] = 1.0;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  og::RRTConnect planner(si);
  planner.setRange(0.05);  // short steps: many motions in both trees
  planner.setProblemDefinition(pdef);
  planner.setup();
  planner.solve(ob::timedPlannerTerminationCondition(1.0));
  return out;
}

}  // namespace modus_bench
