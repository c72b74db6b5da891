// BVH text <-> a plain record of the file: the hierarchy with its channels and the raw
// channel values. Units and angle conventions are the file's own; motion_import converts.
#pragma once

#include <string>
#include <vector>

#include "modus/motion/skeleton.hpp"

namespace modus {

enum class Channel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

struct BvhFile {
  Skeleton skeleton;                           // offsets in file units
  std::vector<std::vector<Channel>> channels;  // per joint, in file order
  double frame_time = 0.0;                     // seconds
  int frames = 0;
  std::vector<double> values;  // frames * channel_count(), degrees for rotations
  int first_motion_line = 0;   // line number of frame 0, for error messages

  int channel_count() const;
};

// Parses BVH text. `source` names the file in errors; every error is an InputError naming
// the line (truncated data, wrong channel counts, non-numbers, NaN, unknown keywords).
BvhFile parse_bvh(const std::string& text, const std::string& source);

// Writes BVH text (numbers with enough digits to round-trip).
std::string write_bvh(const BvhFile& file);

}  // namespace modus
