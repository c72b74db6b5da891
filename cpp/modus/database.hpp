// The motion database: clips of one skeleton, at one frame rate, in metres.
#pragma once

#include <string>
#include <vector>

#include "modus/motion.hpp"
#include "modus/motion_import.hpp"
#include "modus/skeleton.hpp"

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
  void add(const std::string& name, const std::string& label, ImportedMotion imported);
};

// Parses, converts and adds one BVH text.
void add_bvh_clip(Database& db, const std::string& name, const std::string& label, const std::string& bvh_text,
                  const ImportOptions& options);

}  // namespace modus
