#include "modus/body/self_collision.hpp"

#include <algorithm>

namespace modus {

std::vector<CapsulePair> self_collision_pairs(const Skeleton& s, const JointMap& joints, const BodyModel& body) {
  // The arms start at their upper-arm joints.
  const int arm_roots[2] = {joints.limbs(Side::Left).shoulder, joints.limbs(Side::Right).shoulder};
  auto arm_of = [&](const Capsule& c) {
    for (int r : arm_roots)
      if (on_chain(s, c.joint_a, r)) return r;
    return -1;
  };
  std::vector<CapsulePair> pairs;
  for (size_t a = 0; a < body.capsules.size(); ++a) {
    const Capsule& ca = body.capsules[a];
    if (arm_of(ca) < 0) continue;
    for (size_t b = 0; b < body.capsules.size(); ++b) {
      const Capsule& cb = body.capsules[b];
      if (arm_of(cb) >= 0 || cb.to_end_site) continue;  // arms against arms, and the head: left out
      const BodyPart part = joints.part(cb.joint_a);
      if (part != BodyPart::Torso && part != BodyPart::Thigh && part != BodyPart::Shin) continue;
      if (ca.joint_a == cb.joint_b || ca.joint_b == cb.joint_a || ca.joint_a == cb.joint_a) continue;
      pairs.push_back({static_cast<int>(a), static_cast<int>(b)});
    }
  }
  return pairs;
}

double segment_distance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  // Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  const double eps = 1e-12;
  if (a <= eps && e <= eps) return r.norm();
  if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

void capsule_points(const Skeleton& s, const BodyModel& body, const Vec3* wp, const Quat* wr,
                    std::vector<Vec3>& points) {
  points.resize(2 * body.capsules.size());
  for (size_t i = 0; i < body.capsules.size(); ++i)
    capsule_endpoints(s, body.capsules[i], wp, wr, points[2 * i], points[2 * i + 1]);
}

int self_collision(const BodyModel& body, const std::vector<CapsulePair>& pairs, const std::vector<Vec3>& p,
                   double slack_m) {
  for (size_t i = 0; i < pairs.size(); ++i) {
    const int a = pairs[i].a, b = pairs[i].b;
    const double r = body.capsules[a].radius + body.capsules[b].radius - slack_m;
    if (segment_distance(p[2 * a], p[2 * a + 1], p[2 * b], p[2 * b + 1]) < r) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace modus
