#include "modus/body/joint_map.hpp"

#include "modus/core/input_error.hpp"

namespace modus {
namespace {

std::string expand(const std::string& pattern, Side side) {
  std::string out = pattern;
  auto put = [&](const std::string& key, const char* value) {
    for (size_t at = out.find(key); at != std::string::npos; at = out.find(key, at)) out.replace(at, key.size(), value);
  };
  put("{Side}", side == Side::Left ? "Left" : "Right");
  put("{S}", side == Side::Left ? "L" : "R");
  return out;
}

// The first of the names the skeleton has, or -1.
int find_named(const Skeleton& s, const std::vector<std::string>& names, Side side) {
  for (const std::string& n : names) {
    const int j = s.find(expand(n, side));
    if (j >= 0) return j;
  }
  return -1;
}

const char* side_word(Side side) { return side == Side::Left ? "left" : "right"; }

}  // namespace

const std::vector<JointNaming>& builtin_joint_namings() {
  static const std::vector<JointNaming> tables = {
      {"CMU",
       {"Hips"},
       {"Head"},
       {"{Side}Shoulder"},
       {"{Side}Arm"},
       {"{Side}ForeArm"},
       {"{Side}Hand"},
       {"{S}HipJoint"},
       {"{Side}UpLeg"},
       {"{Side}Leg"},
       {"{Side}Foot"},
       {"{Side}ToeBase"}},
      {"Mixamo",
       {"mixamorig:Hips"},
       {"mixamorig:Head"},
       {"mixamorig:{Side}Shoulder"},
       {"mixamorig:{Side}Arm"},
       {"mixamorig:{Side}ForeArm"},
       {"mixamorig:{Side}Hand"},
       {},
       {"mixamorig:{Side}UpLeg"},
       {"mixamorig:{Side}Leg"},
       {"mixamorig:{Side}Foot"},
       {"mixamorig:{Side}ToeBase"}},
  };
  return tables;
}

JointMap::JointMap(const Skeleton& s, const std::vector<JointNaming>& namings) {
  std::vector<std::string> closest;
  std::string closest_scheme;
  for (const JointNaming& naming : namings) {
    std::vector<std::string> missing;
    JointMap m;
    m.scheme_ = naming.scheme;
    m.hips_ = find_named(s, naming.hips, Side::Left);
    if (m.hips_ < 0 && s.size() > 0) m.hips_ = 0;
    m.head_ = find_named(s, naming.head, Side::Left);
    // A role that must be there, and the joint it must hang from directly (-1: anywhere).
    auto need = [&](int& joint, const std::vector<std::string>& names, Side side, const char* role, int parent) {
      joint = find_named(s, names, side);
      const std::string what = std::string(side_word(side)) + " " + role;
      const std::string tried = names.empty() ? "" : " (" + expand(names.front(), side) + ")";
      if (joint < 0)
        missing.push_back(what + tried);
      else if (parent >= 0 && s.joints[joint].parent != parent)
        missing.push_back(what + " " + s.joints[joint].name + " as the child of " + s.joints[parent].name);
    };
    for (Side side : {Side::Left, Side::Right}) {
      LimbJoints& l = m.limbs_[static_cast<int>(side)];
      l.clavicle = find_named(s, naming.clavicle, side);
      l.hip = find_named(s, naming.hip, side);
      need(l.shoulder, naming.upper_arm, side, "upper arm", -1);
      need(l.elbow, naming.forearm, side, "forearm", l.shoulder);
      need(l.wrist, naming.hand, side, "hand", l.elbow);
      need(l.thigh, naming.upper_leg, side, "upper leg", -1);
      need(l.knee, naming.lower_leg, side, "lower leg", l.thigh);
      need(l.ankle, naming.foot, side, "foot", l.knee);
      need(l.toe, naming.toe, side, "toe", -1);
    }
    if (missing.empty()) {
      m.place_parts(s);
      if (m.chest_ >= 0) {
        *this = std::move(m);
        return;
      }
      missing.push_back("a chest above the hips that the arms hang from");
    }
    if (closest_scheme.empty() || missing.size() < closest.size()) closest = missing, closest_scheme = naming.scheme;
  }
  std::string list, schemes;
  for (const std::string& m : closest) list += (list.empty() ? "" : ", ") + m;
  for (const JointNaming& n : namings) schemes += (schemes.empty() ? "" : ", ") + n.scheme;
  throw InputError("skeleton", 0,
                   "the joint map cannot place " + list + " (closest naming: " + closest_scheme +
                       "; namings known: " + schemes + ")");
}

void JointMap::place_parts(const Skeleton& s) {
  const int n = s.size();
  parts_.assign(n, BodyPart::Other);
  sides_.assign(n, -1);
  auto below = [&](int root, auto&& mark) {
    for (int j = 0; j < n; ++j)
      if (on_chain(s, j, root)) mark(j);
  };
  // The chest: where the left arm (its clavicle, when there is one) branches off.
  const LimbJoints& left = limbs_[0];
  chest_ = s.joints[left.clavicle >= 0 ? left.clavicle : left.shoulder].parent;
  spine_.clear();
  for (int j = chest_; j >= 0 && j != hips_; j = s.joints[j].parent) spine_.insert(spine_.begin(), j);
  if (chest_ < 0 || chest_ == hips_ || !on_chain(s, chest_, hips_)) {
    chest_ = -1;
    return;
  }
  parts_[hips_] = BodyPart::Torso;
  for (int j : spine_) parts_[j] = BodyPart::Torso;
  if (head_ >= 0) {
    below(head_, [&](int j) { parts_[j] = BodyPart::Head; });
    for (int j = s.joints[head_].parent; j >= 0 && j != chest_ && j != hips_; j = s.joints[j].parent)
      parts_[j] = BodyPart::Neck;
  }
  for (int side = 0; side < 2; ++side) {
    const LimbJoints& l = limbs_[side];
    const int arm_root = l.clavicle >= 0 ? l.clavicle : l.shoulder;
    for (int j = arm_root; j >= 0 && j != chest_; j = s.joints[j].parent) parts_[j] = BodyPart::Clavicle;
    below(l.wrist, [&](int j) { parts_[j] = BodyPart::Finger; });
    parts_[l.wrist] = BodyPart::Hand;
    parts_[l.elbow] = BodyPart::Forearm;
    parts_[l.shoulder] = BodyPart::UpperArm;
    int leg_root = l.thigh;
    for (int j = s.joints[l.thigh].parent; j >= 0 && j != hips_; j = s.joints[j].parent)
      parts_[j] = BodyPart::Hip, leg_root = j;
    below(l.ankle, [&](int j) { parts_[j] = BodyPart::Toe; });
    parts_[l.ankle] = BodyPart::Foot;
    parts_[l.knee] = BodyPart::Shin;
    parts_[l.thigh] = BodyPart::Thigh;
    for (int root : {arm_root, leg_root}) below(root, [&](int j) { sides_[j] = side; });
  }
}

bool JointMap::sided(int joint, Side& side) const {
  if (sides_[joint] < 0) return false;
  side = static_cast<Side>(sides_[joint]);
  return true;
}

FootJoints JointMap::feet() const {
  FootJoints f;
  for (int side = 0; side < 2; ++side) {
    f.heel[side] = limbs_[side].ankle;
    f.toe[side] = limbs_[side].toe;
  }
  return f;
}

}  // namespace modus
