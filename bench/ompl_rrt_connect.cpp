#include "ompl_rrt_connect.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <queue>
#include <unordered_map>
#include <utility>

#include "modus/core/hashing.hpp"

namespace modus_bench {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// The problem's `valid` on OMPL states, counting calls and remembering answers by value.
class FrameChecker {
 public:
  static constexpr int kMaxCoordinates = 16;
  FrameChecker(const modus::TimedRrtProblem& p, double time_scale, long& checks)
      : p_(p), time_scale_(time_scale), checks_(checks), dims_(p.start.size()) {}

  int dims() const { return static_cast<int>(dims_); }
  // The frame (fractional) of a state's time coordinate.
  double frame_of(const double* v) const { return v[dims_] / time_scale_; }
  bool valid(const modus::RrtConfig& c, int frame) {
    checks_++;
    return p_.valid(c, frame);
  }
  bool state_valid(const double* v) {
    Key key{};
    std::copy(v, v + dims_ + 1, key.begin());
    const auto hit = memo_.find(key);
    if (hit != memo_.end()) return hit->second;
    const int frame = static_cast<int>(std::lround(frame_of(v)));
    const bool ok =
        frame >= p_.start_frame && frame <= p_.goal_frame && valid(Eigen::Map<const modus::RrtConfig>(v, dims_), frame);
    memo_.emplace(key, ok);
    return ok;
  }
  const modus::TimedRrtProblem& problem() const { return p_; }

 private:
  const modus::TimedRrtProblem& p_;
  double time_scale_;
  long& checks_;
  Eigen::Index dims_;
  using Key = std::array<double, kMaxCoordinates>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      modus::Fnv1a h;
      for (double d : k) {
        uint64_t bits;
        std::memcpy(&bits, &d, sizeof bits);
        h.word(bits);
      }
      return static_cast<std::size_t>(h.value());
    }
  };
  std::unordered_map<Key, bool, KeyHash> memo_;
};

const double* values(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

class StateChecker : public ob::StateValidityChecker {
 public:
  StateChecker(const ob::SpaceInformationPtr& si, FrameChecker& f) : ob::StateValidityChecker(si), f_(f) {}
  bool isValid(const ob::State* s) const override { return f_.state_valid(values(s)); }

 private:
  FrameChecker& f_;
};

class TimedMotionValidator : public ob::MotionValidator {
 public:
  TimedMotionValidator(const ob::SpaceInformationPtr& si, FrameChecker& f) : ob::MotionValidator(si), f_(f) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = check(values(s1), values(s2));
    ok ? valid_++ : invalid_++;
    return ok;
  }
  // The last valid state is reported as s1 (time 0) on failure: RRTConnect does not use it.
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    const bool ok = checkMotion(s1, s2);
    if (!ok) {
      if (last.first) si_->copyState(last.first, s1);
      last.second = 0.0;
    }
    return ok;
  }

 private:
  bool check(const double* a, const double* b) const {
    const int n = f_.dims();
    const double ta = f_.frame_of(a), tb = f_.frame_of(b);
    if (!(tb > ta)) return false;  // time only moves forward
    const Eigen::Map<const modus::RrtConfig> ca(a, n), cb(b, n);
    if ((cb - ca).cwiseAbs().maxCoeff() > f_.problem().max_step * (tb - ta) + 1e-12) return false;
    if (!f_.state_valid(b)) return false;
    // The whole frames strictly between, in the order of OMPL's DiscreteMotionValidator:
    // midpoints first, then the halves' midpoints, and so on.
    const int first = static_cast<int>(std::floor(ta)) + 1;
    const int last = static_cast<int>(std::ceil(tb)) - 1;
    if (first > last) return true;
    std::queue<std::pair<int, int>> spans;
    spans.emplace(first, last);
    while (!spans.empty()) {
      const auto [lo, hi] = spans.front();
      spans.pop();
      const int frame = lo + (hi - lo) / 2;
      if (!f_.valid(ca + ((frame - ta) / (tb - ta)) * (cb - ca), frame)) return false;
      if (lo < frame) spans.emplace(lo, frame - 1);
      if (frame < hi) spans.emplace(frame + 1, hi);
    }
    return true;
  }
  FrameChecker& f_;
};

// RealVectorStateSampler with its own seed.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// Waypoints (configuration, time), times increasing from start_frame to goal_frame, to one
// configuration per whole frame by linear interpolation.
std::vector<modus::RrtConfig> per_frame(const og::PathGeometric& path, const FrameChecker& f, int t0, int t1) {
  std::vector<modus::RrtConfig> out;
  const int dims = f.dims();
  const std::size_t n = path.getStateCount();
  std::size_t i = 0;
  for (int frame = t0; frame <= t1; ++frame) {
    while (i + 2 < n && f.frame_of(values(path.getState(i + 1))) < frame) ++i;
    const double* a = values(path.getState(i));
    const double* b = values(path.getState(std::min(i + 1, n - 1)));
    const double ta = f.frame_of(a), span = f.frame_of(b) - ta;
    const double u = span > 0.0 ? std::clamp((frame - ta) / span, 0.0, 1.0) : 0.0;
    const Eigen::Map<const modus::RrtConfig> ca(a, dims), cb(b, dims);
    out.push_back(ca + u * (cb - ca));
  }
  return out;
}

}  // namespace

void init_ompl(uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(seed);
}

RrtRun run_ompl_rrt_connect(const modus::TimedRrtProblem& p, uint32_t seed, double budget_s, double time_scale) {
  RrtRun run;
  const int dims = static_cast<int>(p.start.size());
  if (dims + 1 > FrameChecker::kMaxCoordinates) return run;
  FrameChecker frames(p, time_scale, run.checks);

  auto space = std::make_shared<ob::RealVectorStateSpace>(dims + 1);
  ob::RealVectorBounds bounds(dims + 1);
  for (int d = 0; d < dims; ++d) bounds.setLow(d, p.lower[d]), bounds.setHigh(d, p.upper[d]);
  bounds.setLow(dims, time_scale * p.start_frame);
  bounds.setHigh(dims, time_scale * p.goal_frame);
  space->setBounds(bounds);
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) -> ob::StateSamplerPtr { return std::make_shared<SeededSampler>(s, seed); });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<StateChecker>(si, frames));
  si->setMotionValidator(std::make_shared<TimedMotionValidator>(si, frames));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int d = 0; d < dims; ++d) start[d] = p.start[d], goal[d] = p.goal[d];
  start[dims] = time_scale * p.start_frame;
  goal[dims] = time_scale * p.goal_frame;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, 1e-9);

  og::RRTConnect planner(si);
  planner.setProblemDefinition(pdef);
  planner.setup();
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = planner.solve(ob::timedPlannerTerminationCondition(budget_s));
  run.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  run.success = status == ob::PlannerStatus::EXACT_SOLUTION;
  // Out of time: with no path, or (RRTConnect 1.5 keeps the start tree's nearest) an approximate one.
  run.timed_out = status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
  if (run.success)
    run.path = per_frame(*pdef->getSolutionPath()->as<og::PathGeometric>(), frames, p.start_frame, p.goal_frame);
  return run;
}

}  // namespace modus_bench
