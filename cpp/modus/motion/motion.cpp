#include "modus/motion/motion.hpp"

#include <cmath>

namespace modus {

std::vector<Vec3> joint_positions(const Skeleton& skeleton, const Motion& motion) {
  std::vector<Vec3> out(static_cast<size_t>(motion.frames()) * motion.joint_count);
  std::vector<Quat> rotations(motion.joint_count);
  for (int f = 0; f < motion.frames(); ++f)
    forward_kinematics(skeleton, motion.root_positions[f], motion.pose(f),
                       &out[static_cast<size_t>(f) * motion.joint_count], rotations.data());
  return out;
}

Motion resample(const Motion& motion, double fps) {
  Motion out;
  out.fps = fps;
  out.joint_count = motion.joint_count;
  if (motion.frames() == 0) return out;
  const double duration = (motion.frames() - 1) / motion.fps;
  const int frames = static_cast<int>(std::floor(duration * fps + 1e-9)) + 1;
  out.resize(frames);
  for (int f = 0; f < frames; ++f) {
    const double src = f * motion.fps / fps;
    const int a = std::min(static_cast<int>(std::floor(src + 1e-9)), motion.frames() - 1);
    const int b = std::min(a + 1, motion.frames() - 1);
    const double t = std::max(0.0, src - a);
    out.root_positions[f] = (1.0 - t) * motion.root_positions[a] + t * motion.root_positions[b];
    for (int j = 0; j < motion.joint_count; ++j)
      out.pose(f)[j] = t < 1e-9 ? motion.pose(a)[j] : motion.pose(a)[j].slerp(t, motion.pose(b)[j]);
  }
  return out;
}

}  // namespace modus
