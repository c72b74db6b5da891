#include "modus/planner/timed_rrt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modus/core/easing.hpp"

namespace modus {
namespace {

struct Node {
  RrtConfig c;
  int t;
  int parent;
};

struct Tree {
  std::vector<Node> nodes;
  bool forward;  // grows forward in time (from the start) or backward (from the goal)
  // Can an edge run from node (c, t) of this tree to a state at time ts? Forward trees
  // reach later times, backward trees earlier ones.
  bool toward(int t, int ts) const { return forward ? ts > t : ts < t; }
};

// The largest coordinate's size. A loop rather than Eigen's cwiseAbs().maxCoeff(), which GCC
// 12 warns may read uninitialised coordinates of the inline storage (it does not).
double inf_norm(const RrtConfig& v) {
  double m = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) m = std::max(m, std::abs(v[i]));
  return m;
}

class Search {
 public:
  Search(const TimedRrtProblem& p, TimedRrtResult& r) : p_(p), r_(r) {}

  bool valid(const RrtConfig& c, int t) {
    r_.checks++;
    return p_.valid(c, t);
  }
  // The straight edge between (a, ta) and (b, tb), every frame strictly after ta up to tb
  // (either order of times); its endpoints' speeds are checked by the caller.
  bool edge_free(const RrtConfig& a, int ta, const RrtConfig& b, int tb) {
    const int n = std::abs(tb - ta);
    const int dir = tb > ta ? 1 : -1;
    for (int k = 1; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      if (!valid(a + u * (b - a), ta + dir * k)) return false;
    }
    return true;
  }
  bool speed_ok(const RrtConfig& a, int ta, const RrtConfig& b, int tb) const {
    return ta != tb && inf_norm(b - a) <= p_.max_step * std::abs(tb - ta) + 1e-12;
  }
  // Nearest node able to reach the state (c, t) in its time direction, or -1.
  int nearest(const Tree& tree, const RrtConfig& c, int t, bool feasible_only) const {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < tree.nodes.size(); ++i) {
      const Node& n = tree.nodes[i];
      if (!tree.toward(n.t, t)) continue;
      const double dc = inf_norm(c - n.c);
      if (feasible_only && dc > p_.max_step * std::abs(t - n.t) + 1e-12) continue;
      const double d = dc + p_.max_step * std::abs(t - n.t) * 0.25;
      if (d < best_d) best_d = d, best = static_cast<int>(i);
    }
    return best;
  }
  // One step from the tree's nearest node toward the sample; the new node's index or -1.
  int extend(Tree& tree, const RrtConfig& c, int t, int max_frames) {
    const int i = nearest(tree, c, t, false);
    if (i < 0) return -1;
    const Node from = tree.nodes[i];
    const int dt = std::min(std::abs(t - from.t), max_frames);
    const int nt = from.t + (tree.forward ? dt : -dt);
    RrtConfig delta = c - from.c;
    const double reach = p_.max_step * dt;
    const double len = inf_norm(delta);
    if (len > reach) delta *= reach / len;
    const RrtConfig nc = from.c + delta;
    if (!edge_free(from.c, from.t, nc, nt)) return -1;
    tree.nodes.push_back({nc, nt, i});
    return static_cast<int>(tree.nodes.size()) - 1;
  }

 private:
  const TimedRrtProblem& p_;
  TimedRrtResult& r_;
};

// Linear interpolation of waypoints (times increasing) at every frame.
std::vector<RrtConfig> per_frame(const std::vector<Node>& way) {
  std::vector<RrtConfig> out;
  out.push_back(way.front().c);
  for (size_t i = 1; i < way.size(); ++i) {
    const int n = way[i].t - way[i - 1].t;
    for (int k = 1; k <= n; ++k) out.push_back(way[i - 1].c + (static_cast<double>(k) / n) * (way[i].c - way[i - 1].c));
  }
  return out;
}

}  // namespace

std::vector<RrtConfig> eased_path(const RrtConfig& start, const RrtConfig& goal, int frames) {
  std::vector<RrtConfig> out;
  for (int k = 0; k <= frames; ++k) {
    const double u = frames > 0 ? static_cast<double>(k) / frames : 1.0;
    out.push_back(start + smoothstep(u) * (goal - start));
  }
  return out;
}

double max_path_step(const std::vector<RrtConfig>& path) {
  double m = 0.0;
  for (size_t i = 1; i < path.size(); ++i) m = std::max(m, inf_norm(path[i] - path[i - 1]));
  return m;
}

TimedRrtResult plan_timed_rrt(const TimedRrtProblem& p, Random& rng, const TimedRrtOptions& o) {
  TimedRrtResult r;
  Search search(p, r);
  const int t0 = p.start_frame, t1 = p.goal_frame;
  if (t1 <= t0 || !search.speed_ok(p.start, t0, p.goal, t1)) return r;  // the arm cannot get there in time
  if (!search.valid(p.start, t0) || !search.valid(p.goal, t1)) return r;
  if (o.try_direct) {
    std::vector<RrtConfig> path = eased_path(p.start, p.goal, t1 - t0);
    bool free = max_path_step(path) <= p.max_step + 1e-12;
    for (int k = 1; free && k < t1 - t0; ++k) free = search.valid(path[k], t0 + k);
    if (free) {
      r.success = r.direct = true;
      r.path = std::move(path);
      return r;
    }
  }
  Tree a{{{p.start, t0, -1}}, true};
  Tree b{{{p.goal, t1, -1}}, false};
  const int dims = static_cast<int>(p.start.size());
  int join_a = -1, join_b = -1;
  for (r.iterations = 1; r.iterations <= o.max_iterations && join_a < 0; ++r.iterations) {
    RrtConfig c(dims);
    const bool to_goal = rng.uniform() < o.goal_bias;
    for (int d = 0; d < dims; ++d) c[d] = p.lower[d] + rng.uniform() * (p.upper[d] - p.lower[d]);
    int t = t0 + 1 + rng.below(std::max(1, t1 - t0 - 1));
    if (to_goal) c = a.forward ? p.goal : p.start, t = a.forward ? t1 : t0;
    const int n = search.extend(a, c, t, o.max_extend_frames);
    if (n >= 0) {
      const Node& fresh = a.nodes[n];
      // Connect: the other tree's nearest node that can meet the new one in time.
      const int m = search.nearest(b, fresh.c, fresh.t, true);
      if (m >= 0 && search.edge_free(b.nodes[m].c, b.nodes[m].t, fresh.c, fresh.t)) join_a = n, join_b = m;
    }
    if (join_a < 0) std::swap(a, b);
  }
  r.tree_nodes = static_cast<int>(a.nodes.size() + b.nodes.size());
  if (join_a < 0) return r;
  if (!a.forward) std::swap(a, b), std::swap(join_a, join_b);
  std::vector<Node> way;
  for (int i = join_a; i >= 0; i = a.nodes[i].parent) way.push_back(a.nodes[i]);
  std::reverse(way.begin(), way.end());
  for (int i = join_b; i >= 0; i = b.nodes[i].parent) way.push_back(b.nodes[i]);
  r.path = per_frame(way);
  // Shortcuts: a straight piece between two frames of the path replaces what lies between.
  const int frames = t1 - t0;
  for (int k = 0; k < o.shortcut_rounds && frames > 2; ++k) {
    int i = rng.below(frames), j = rng.below(frames + 1);
    if (i > j) std::swap(i, j);
    if (j - i < 2 || !search.speed_ok(r.path[i], i, r.path[j], j)) continue;
    if (!search.edge_free(r.path[i], t0 + i, r.path[j], t0 + j)) continue;
    for (int f = i + 1; f < j; ++f)
      r.path[f] = r.path[i] + (static_cast<double>(f - i) / (j - i)) * (r.path[j] - r.path[i]);
  }
  r.success = true;
  return r;
}

}  // namespace modus
