#include "modus/graph/segment_track.hpp"

#include <algorithm>

namespace modus {

SegmentTrack make_segment_track(const Skeleton& skeleton, const BodyModel& body, const Motion& motion, int first_frame,
                                int last_frame, int sample_step, const GroundPose* origin_override) {
  SegmentTrack t;
  const GroundPose origin = origin_override ? *origin_override : motion.ground(first_frame);
  const GroundFrame origin_frame(origin);
  for (int f = first_frame; f <= last_frame; ++f) t.root.push_back(origin.relative(motion.ground(f)));
  for (size_t i = 1; i < t.root.size(); ++i)
    t.length += planar_length(t.root[i].x - t.root[i - 1].x, t.root[i].z - t.root[i - 1].z);

  const int n = last_frame - first_frame;
  for (int k = 0; k < n; k += sample_step) t.sample_frames.push_back(k);
  t.sample_frames.push_back(n);

  for (const Capsule& c : body.capsules) {
    t.radii.push_back(c.radius);  // joint a
    t.radii.push_back(c.radius);  // midpoint
    t.radii.push_back(c.radius);  // joint b (or end site)
  }
  std::vector<Vec3> wp(skeleton.size());
  std::vector<Quat> wr(skeleton.size());
  for (int k : t.sample_frames) {
    const int f = first_frame + k;
    forward_kinematics(skeleton, motion.root_positions[f], motion.pose(f), wp.data(), wr.data());
    const size_t start = t.points.size();
    for (const Capsule& c : body.capsules) {
      Vec3 a, b;
      capsule_endpoints(skeleton, c, wp.data(), wr.data(), a, b);
      for (const Vec3& p : {a, Vec3(0.5 * (a + b)), b}) {
        double lx, lz;
        origin_frame.local(p.x(), p.z(), lx, lz);
        t.points.push_back({lx, p.y(), lz});
      }
    }
    Vec3 centre = Vec3::Zero();
    for (size_t i = start; i < t.points.size(); ++i) centre += t.points[i];
    centre /= static_cast<double>(t.points.size() - start);
    centre.y() = 0.0;
    double r = 0.0;
    for (size_t i = start; i < t.points.size(); ++i)
      r = std::max(r, planar_length(t.points[i].x() - centre.x(), t.points[i].z() - centre.z()) + t.radii[i - start]);
    t.sample_centers.push_back(centre);
    t.sample_radii.push_back(r);
  }
  return t;
}

}  // namespace modus
