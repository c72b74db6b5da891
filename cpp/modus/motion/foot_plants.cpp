#include "modus/motion/foot_plants.hpp"

#include <algorithm>
#include <limits>

namespace modus {
namespace {

// Runs of true in `on` after filling short gaps and dropping short runs.
std::vector<std::pair<int, int>> clean_runs(std::vector<char> on, int max_gap, int min_run) {
  const int n = static_cast<int>(on.size());
  for (int i = 0; i < n;) {
    if (on[i]) {
      ++i;
      continue;
    }
    int j = i;
    while (j < n && !on[j]) ++j;
    if (i > 0 && j < n && j - i <= max_gap) std::fill(on.begin() + i, on.begin() + j, 1);
    i = j;
  }
  std::vector<std::pair<int, int>> runs;
  for (int i = 0; i < n;) {
    if (!on[i]) {
      ++i;
      continue;
    }
    int j = i;
    while (j < n && on[j]) ++j;
    if (j - i >= min_run) runs.push_back({i, j - 1});
    i = j;
  }
  return runs;
}

}  // namespace

std::vector<FootPlant> detect_foot_plants(const Skeleton& skeleton, const Motion& motion, const FootJoints& feet,
                                          const PlantParams& params) {
  const int n = motion.frames(), J = motion.joint_count;
  const std::vector<Vec3> p = joint_positions(skeleton, motion);
  std::vector<FootPlant> plants;
  for (int side = 0; side < 2; ++side) {
    std::vector<char> on(n, 0);
    for (int joint : {feet.heel[side], feet.toe[side]}) {
      double lowest = std::numeric_limits<double>::max();
      for (int f = 0; f < n; ++f) lowest = std::min(lowest, p[static_cast<size_t>(f) * J + joint].y());
      for (int f = 0; f < n; ++f) {
        const int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
        Vec3 v =
            (p[static_cast<size_t>(b) * J + joint] - p[static_cast<size_t>(a) * J + joint]) * (motion.fps / (b - a));
        v.y() = 0.0;
        const bool low = p[static_cast<size_t>(f) * J + joint].y() < lowest + params.height_tolerance_m;
        if (low && v.norm() < params.speed_threshold_mps) on[f] = 1;
      }
    }
    for (auto [first, last] : clean_runs(on, params.max_gap_frames, params.min_plant_frames))
      if (first > 0) plants.push_back({static_cast<Side>(side), first, last});
  }
  std::sort(plants.begin(), plants.end(),
            [](const FootPlant& a, const FootPlant& b) { return a.first_frame < b.first_frame; });
  return plants;
}

}  // namespace modus
