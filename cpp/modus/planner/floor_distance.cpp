#include "modus/planner/floor_distance.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace modus {

FloorDistance::FloorDistance(const Scene& scene, double goal_x, double goal_z, double cell, double inflate)
    : min_x_(scene.min_x), min_z_(scene.min_z), cell_(cell) {
  nx_ = std::max(1, static_cast<int>(std::ceil((scene.max_x - scene.min_x) / cell)));
  nz_ = std::max(1, static_cast<int>(std::ceil((scene.max_z - scene.min_z) / cell)));
  const double inf = std::numeric_limits<double>::infinity();
  distance_.assign(static_cast<size_t>(nx_) * nz_, inf);
  std::vector<char> blocked(distance_.size(), 0);
  for (const Box& b : scene.boxes) {
    // Only the cells under the box's bounding square need the exact test.
    const double r = b.bounding_radius() + inflate;
    const int x0 = std::max(0, static_cast<int>((b.center_x - r - min_x_) / cell));
    const int x1 = std::min(nx_ - 1, static_cast<int>((b.center_x + r - min_x_) / cell));
    const int z0 = std::max(0, static_cast<int>((b.center_z - r - min_z_) / cell));
    const int z1 = std::min(nz_ - 1, static_cast<int>((b.center_z + r - min_z_) / cell));
    for (int i = x0; i <= x1; ++i)
      for (int k = z0; k <= z1; ++k)
        if (b.footprint_distance(min_x_ + (i + 0.5) * cell, min_z_ + (k + 0.5) * cell) <= inflate)
          blocked[static_cast<size_t>(k) * nx_ + i] = 1;
  }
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
        if (blocked[n]) continue;
        const double nd = d + (di != 0 && dk != 0 ? diagonal : cell);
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
  return c < 0 ? std::numeric_limits<double>::infinity() : distance_[c];
}

bool FloorDistance::reachable(double x, double z) const { return std::isfinite(at(x, z)); }

}  // namespace modus
