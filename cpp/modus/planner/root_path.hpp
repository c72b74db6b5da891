// Where a partial motion takes the root, frame by frame, on the floor: what the planner's goal
// test reads. A track of ground poses (frames 0..n relative to the first) placed at an origin,
// with an offset that fades out over the first frames (a transition's entry, as synthesis
// blends it); or the root standing still at the origin.
#pragma once

#include <vector>

#include "modus/core/easing.hpp"
#include "modus/core/math.hpp"

namespace modus {

struct RootPath {
  const std::vector<GroundPose>* track = nullptr;  // null: standing still at `origin`
  GroundPose origin;
  Vec3 entry_shift = Vec3::Zero();  // the offset at frame 0, in the track's frame
  int blend_frames = 0;             // over which it fades out
  int frames = 0;                   // n; 0: no frames of its own (a superimposed layer)

  // Where the root stands at frame k (1..frames), given `placed` = GroundFrame(origin).
  void at(const GroundFrame& placed, int k, double& x, double& z) const {
    if (!track) {
      x = origin.x, z = origin.z;
      return;
    }
    const double w = blend_frames > 0 ? fade_out(static_cast<double>(k) / blend_frames) : 0.0;
    placed.place((*track)[k].x + w * entry_shift.x(), (*track)[k].z + w * entry_shift.z(), x, z);
  }
};

}  // namespace modus
