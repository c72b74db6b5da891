// What the planner needs to know about a motion segment without synthesising it: the
// ground-projected root over its frames and sampled body points, both in the frame of the
// segment's first ground pose.
#pragma once

#include <vector>

#include "modus/body/body_model.hpp"
#include "modus/motion/motion.hpp"

namespace modus {

struct SegmentTrack {
  std::vector<GroundPose> root;      // every frame, relative to the first
  std::vector<int> sample_frames;    // frames whose body points are kept
  std::vector<Vec3> points;          // sample_frames.size() * radii.size()
  std::vector<double> radii;         // one per body point
  std::vector<Vec3> sample_centers;  // per sample frame: centre of a circle holding every point
  std::vector<double> sample_radii;  // per sample frame: that circle's radius (points' radii included)
  double length = 0.0;               // ground path length of the root, metres
};

// Body points: every joint a capsule touches and every capsule's midpoint, with the capsule's radius.
// `origin` is the ground pose the track is expressed in: by default the first frame's.
SegmentTrack make_segment_track(const Skeleton& skeleton, const BodyModel& body, const Motion& motion, int first_frame,
                                int last_frame, int sample_step, const GroundPose* origin = nullptr);

}  // namespace modus
