#include "modus/motion/database.hpp"

#include "modus/core/input_error.hpp"

namespace modus {

int Database::total_frames() const {
  int n = 0;
  for (const Clip& c : clips) n += c.motion.frames();
  return n;
}

void Database::add(const std::string& name, const std::string& label, const Skeleton& clip_skeleton, Motion motion,
                   const std::vector<std::string>& clip_warnings) {
  if (clips.empty()) {
    skeleton = clip_skeleton;
    fps = motion.fps;
  } else {
    const Skeleton& s = clip_skeleton;
    if (s.size() != skeleton.size())
      throw InputError(name, 0,
                       "has " + std::to_string(s.size()) + " joints, the database's skeleton has " +
                           std::to_string(skeleton.size()) + " (clips of one actor are needed)");
    for (int i = 0; i < s.size(); ++i) {
      if (s.joints[i].name != skeleton.joints[i].name || s.joints[i].parent != skeleton.joints[i].parent)
        throw InputError(name, 0,
                         "joint " + std::to_string(i) + " is '" + s.joints[i].name + "', the database has '" +
                             skeleton.joints[i].name + "'");
      if ((s.joints[i].offset - skeleton.joints[i].offset).norm() > 1e-3)
        throw InputError(name, 0, "bone '" + s.joints[i].name + "' differs in length from the database's skeleton");
    }
  }
  for (const std::string& w : clip_warnings) warnings.push_back(w);
  clips.push_back({name, label, std::move(motion)});
}

}  // namespace modus
