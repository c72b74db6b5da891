#include "modus/motion/deformation.hpp"

#include <vector>

namespace modus {

Motion deform_segment(const Motion& source, int first, int last, double beta) {
  Motion m;
  m.fps = source.fps;
  m.joint_count = source.joint_count;
  for (int f = first; f <= last; ++f) m.push_frame(source.root_positions[f], source.pose(f));
  const int n = m.frames();
  if (beta == 0.0 || n < 2) return m;
  // How many iterations turn frame j: every i with i <= j <= n-1-i.
  std::vector<Vec3> v(n - 1);
  for (int j = 0; j + 1 < n; ++j) v[j] = m.root_positions[j + 1] - m.root_positions[j];
  for (int j = 0; j < n; ++j) {
    const int turns = std::min(j, n - 1 - j) + 1;
    const Quat r = yaw_quat(beta * turns);
    m.pose(j)[0] = (r * m.pose(j)[0]).normalized();
    if (j + 1 < n) v[j] = r * v[j];
  }
  for (int j = 0; j + 1 < n; ++j) m.root_positions[j + 1] = m.root_positions[j] + v[j];
  return m;
}

double deformation_quality(const Skeleton& s, const FootJoints& feet, const Motion& original, const Motion& deformed,
                           const DeformationQualityWeights& w) {
  const std::vector<Vec3> a = joint_positions(s, original), b = joint_positions(s, deformed);
  const int n = original.frames(), J = original.joint_count;
  double heel = 0.0, toe = 0.0;
  for (int f = 0; f < n; ++f)
    for (int side = 0; side < 2; ++side) {
      const size_t h = static_cast<size_t>(f) * J + feet.heel[side], t = static_cast<size_t>(f) * J + feet.toe[side];
      heel += (a[h] - b[h]).squaredNorm();
      toe += (a[t] - b[t]).squaredNorm();
    }
  const double count = 2.0 * n;
  return w.heel * heel / count + w.toe * toe / count;
}

}  // namespace modus
