#include "modus/body/body_model.hpp"

#include <algorithm>

namespace modus {
namespace {

// Radius of a bone's capsule from the body part it starts in and how long it is, metres.
// Fingers get none (the hand's capsule covers them).
double bone_radius(BodyPart part, double length) {
  switch (part) {
    case BodyPart::Finger:
      return 0.0;
    case BodyPart::Head:
      return 0.1;
    case BodyPart::Torso:
      return 0.12;
    case BodyPart::Neck:
      return 0.06;
    case BodyPart::Thigh:
      return std::clamp(0.18 * length, 0.05, 0.09);
    case BodyPart::Hand:
      return 0.04;
    default:
      return std::clamp(0.15 * length, 0.03, 0.06);
  }
}

// Bones shorter than this are covered by their parent's capsule.
constexpr double kShortestBone = 0.02;
// The skull: from the head joint to its end site.
constexpr double kHeadRadius = 0.1;

}  // namespace

BodyModel make_body_model(const Skeleton& s, const JointMap& joints) {
  BodyModel body;
  for (int j = 1; j < s.size(); ++j) {
    const int p = s.joints[j].parent;
    const double length = s.joints[j].offset.norm();
    if (length < kShortestBone) continue;
    const double r = bone_radius(joints.part(p), length);
    if (r > 0.0) body.capsules.push_back({p, j, r, false});
  }
  // The head has no child joint: its end site gives the top of the skull.
  const int head = joints.head();
  if (head >= 0 && s.joints[head].has_end_site) body.capsules.push_back({head, head, kHeadRadius, true});
  return body;
}

void capsule_endpoints(const Skeleton& s, const Capsule& c, const Vec3* wp, const Quat* wr, Vec3& a, Vec3& b) {
  a = wp[c.joint_a];
  b = c.to_end_site ? wp[c.joint_a] + wr[c.joint_a] * s.joints[c.joint_a].end_site : wp[c.joint_b];
}

}  // namespace modus
