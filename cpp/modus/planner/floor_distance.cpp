#include "modus/planner/floor_distance.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace modus {

FloorDistance::FloorDistance(const FloorPlan& plan, double goal_x, double goal_z)
    : min_x_(plan.min_x), min_z_(plan.min_z), cell_(plan.cell) {
  const double cell = plan.cell;
  nx_ = std::max(1, static_cast<int>(std::ceil((plan.max_x - plan.min_x) / cell)));
  nz_ = std::max(1, static_cast<int>(std::ceil((plan.max_z - plan.min_z) / cell)));
  const double inf = std::numeric_limits<double>::infinity();
  distance_.assign(static_cast<size_t>(nx_) * nz_, inf);
  // Each cell: 0 free, 1 blocked, 2 + k in portal k.
  std::vector<int> kind(distance_.size(), 0);
  // Only the cells under a box's bounding square (grown by `reach`) need the exact test.
  auto for_cells = [&](const Box& b, double reach, auto&& visit) {
    const double r = b.bounding_radius() + reach;
    const int x0 = std::max(0, static_cast<int>((b.center_x - r - min_x_) / cell));
    const int x1 = std::min(nx_ - 1, static_cast<int>((b.center_x + r - min_x_) / cell));
    const int z0 = std::max(0, static_cast<int>((b.center_z - r - min_z_) / cell));
    const int z1 = std::min(nz_ - 1, static_cast<int>((b.center_z + r - min_z_) / cell));
    for (int i = x0; i <= x1; ++i)
      for (int k = z0; k <= z1; ++k) visit(i, k, min_x_ + (i + 0.5) * cell, min_z_ + (k + 0.5) * cell);
  };
  for (const FloorPlan::Block& block : plan.blocks)
    for_cells(block.box, block.clearance, [&](int i, int k, double x, double z) {
      if (block.box.footprint_distance(x, z) <= block.clearance) kind[static_cast<size_t>(k) * nx_ + i] = 1;
    });
  for (size_t p = 0; p < plan.portals.size(); ++p)
    for_cells(plan.portals[p].region, 0.0, [&](int i, int k, double x, double z) {
      if (plan.portals[p].region.footprint_distance(x, z) <= 0.0)
        kind[static_cast<size_t>(k) * nx_ + i] = 2 + static_cast<int>(p);
    });
  const int goal = index(goal_x, goal_z);
  if (goal < 0) return;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  distance_[goal] = 0.0;
  open.push({0.0, goal});
  const double diagonal = cell * std::sqrt(2.0);
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > distance_[c]) continue;
    const int i = c % nx_, k = c / nx_;
    for (int di = -1; di <= 1; ++di)
      for (int dk = -1; dk <= 1; ++dk) {
        const int a = i + di, b = k + dk;
        if ((di == 0 && dk == 0) || a < 0 || b < 0 || a >= nx_ || b >= nz_) continue;
        const int n = b * nx_ + a;
        if (kind[n] == 1) continue;
        // Stepping into a portal from anywhere else crosses it: its cost, once.
        const double toll = kind[n] >= 2 && kind[n] != kind[c] ? plan.portals[kind[n] - 2].cost : 0.0;
        const double nd = d + (di != 0 && dk != 0 ? diagonal : cell) + toll;
        if (nd < distance_[n]) {
          distance_[n] = nd;
          open.push({nd, n});
        }
      }
  }
}

int FloorDistance::index(double x, double z) const {
  const int i = static_cast<int>(std::floor((x - min_x_) / cell_));
  const int k = static_cast<int>(std::floor((z - min_z_) / cell_));
  if (i < 0 || k < 0 || i >= nx_ || k >= nz_) return -1;
  return k * nx_ + i;
}

double FloorDistance::at(double x, double z) const {
  const int c = index(x, z);
  if (c < 0) return std::numeric_limits<double>::infinity();
  if (std::isfinite(distance_[c])) return distance_[c];
  // A blocked cell (within a box's clearance) where the character really stands, as after
  // letting go of a door right beside it: the way on from the nearest free cells around.
  constexpr int kReach = 2;
  const int i = c % nx_, k = c / nx_;
  double best = std::numeric_limits<double>::infinity();
  for (int di = -kReach; di <= kReach; ++di)
    for (int dk = -kReach; dk <= kReach; ++dk) {
      const int a = i + di, b = k + dk;
      if (a < 0 || b < 0 || a >= nx_ || b >= nz_) continue;
      best = std::min(best, distance_[static_cast<size_t>(b) * nx_ + a] + cell_ * std::sqrt(double(di * di + dk * dk)));
    }
  return best;
}

bool FloorDistance::reachable(double x, double z) const { return std::isfinite(at(x, z)); }

}  // namespace modus
