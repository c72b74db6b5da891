#include "rrt_run.hpp"

namespace modus_bench {

bool path_solves(const modus::TimedRrtProblem& p, const std::vector<modus::RrtConfig>& path) {
  if (static_cast<int>(path.size()) != p.goal_frame - p.start_frame + 1) return false;
  if ((path.front() - p.start).cwiseAbs().maxCoeff() > 1e-9 || (path.back() - p.goal).cwiseAbs().maxCoeff() > 1e-9)
    return false;
  for (size_t k = 0; k < path.size(); ++k) {
    if (!p.valid(path[k], p.start_frame + static_cast<int>(k))) return false;
    if (k > 0 && (path[k] - path[k - 1]).cwiseAbs().maxCoeff() > p.max_step + 1e-9) return false;
  }
  return true;
}

double path_length(const std::vector<modus::RrtConfig>& path) {
  double length = 0.0;
  for (size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  return length;
}

}  // namespace modus_bench
