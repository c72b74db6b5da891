// Conversion at the edge between BVH files (their own units, Euler angles in degrees, any
// frame rate) and the core's motions (metres, quaternions, a fixed frame rate).
#pragma once

#include <string>
#include <vector>

#include "modus/io/bvh.hpp"
#include "modus/motion/database.hpp"
#include "modus/motion/motion.hpp"

namespace modus {

struct ImportOptions {
  double unit_m = 0.0;   // metres per file unit; 0 guesses from the skeleton's height
  int first_frame = -1;  // file frame to start at; -1 drops a reference pose at frame 0 if there is one
  int last_frame = -1;   // inclusive; -1 is the last frame
  double fps = 60.0;     // frame rate of the result
};

struct ImportedMotion {
  Skeleton skeleton;  // metres
  Motion motion;      // at ImportOptions::fps
  double unit_m = 1.0;
  bool dropped_reference_frame = false;
  std::vector<std::string> warnings;  // e.g. repaired glitch frames
};

ImportedMotion import_bvh(const BvhFile& file, const ImportOptions& options, const std::string& source);

// A BVH record of a motion in metres: root with 6 channels, every joint ZYX rotations.
BvhFile export_bvh(const Skeleton& skeleton, const Motion& motion);

// Parses, converts and adds one BVH text to a database.
void add_bvh_clip(Database& db, const std::string& name, const std::string& label, const std::string& bvh_text,
                  const ImportOptions& options);

// Rotation of BVH Euler angles (degrees) applied in channel order.
Quat euler_to_quat(const std::vector<Channel>& channels, const double* values);

}  // namespace modus
