#include "modus/body/body_model.hpp"

#include <algorithm>
#include <string>

namespace modus {
namespace {

// Radius of a bone's capsule from what the bone is and how long it is.
double bone_radius(const std::string& parent_name, double length) {
  if (name_has(parent_name, {"finger", "thumb", "index", "middle", "ring", "pinky"})) return 0.0;
  if (name_has(parent_name, {"head"})) return 0.1;
  if (name_has(parent_name, {"spine", "back", "chest", "hips", "pelvis", "torso", "abdomen"})) return 0.12;
  if (name_has(parent_name, {"neck"})) return 0.06;
  if (name_has(parent_name, {"upleg", "thigh", "upperleg"})) return std::clamp(0.18 * length, 0.05, 0.09);
  if (name_has(parent_name, {"hand", "wrist"})) return 0.04;
  return std::clamp(0.15 * length, 0.03, 0.06);
}

}  // namespace

BodyModel make_body_model(const Skeleton& s) {
  BodyModel body;
  for (int j = 1; j < s.size(); ++j) {
    const int p = s.joints[j].parent;
    const double length = s.joints[j].offset.norm();
    if (length < 0.02) continue;
    const double r = bone_radius(s.joints[p].name, length);
    if (r > 0.0) body.capsules.push_back({p, j, r, false});
  }
  // The head has no child joint: its end site gives the top of the skull.
  for (int j = 0; j < s.size(); ++j)
    if (s.joints[j].has_end_site && name_has(s.joints[j].name, {"head"})) body.capsules.push_back({j, j, 0.1, true});
  return body;
}

void capsule_endpoints(const Skeleton& s, const Capsule& c, const Vec3* wp, const Quat* wr, Vec3& a, Vec3& b) {
  a = wp[c.joint_a];
  b = c.to_end_site ? wp[c.joint_a] + wr[c.joint_a] * s.joints[c.joint_a].end_site : wp[c.joint_b];
}

}  // namespace modus
