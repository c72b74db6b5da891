// The motion database: clips of one skeleton, at one frame rate, in metres.
#pragma once

#include <string>
#include <vector>

#include "modus/motion/motion.hpp"
#include "modus/motion/skeleton.hpp"

namespace modus {

struct Clip {
  std::string name;
  std::string label;
  Motion motion;
};

struct Database {
  Skeleton skeleton;
  std::vector<Clip> clips;
  std::vector<std::string> warnings;
  double fps = 60.0;

  int total_frames() const;
  // Adds a clip; its skeleton must match the database's (same joints, offsets within 1 mm).
  void add(const std::string& name, const std::string& label, const Skeleton& skeleton, Motion motion,
           const std::vector<std::string>& clip_warnings = {});
};

}  // namespace modus
