#include "modus/body/joint_map.hpp"

#include <catch2/catch.hpp>

#include "test_support.hpp"

using namespace modus;

namespace {

const Skeleton& cmu() { return test::character().database().skeleton; }

// The CMU skeleton with every joint renamed.
Skeleton renamed(const std::function<std::string(const std::string&)>& rename) {
  Skeleton s = cmu();
  for (Joint& j : s.joints) j.name = rename(j.name);
  return s;
}

std::string name_of(const Skeleton& s, int joint) { return joint < 0 ? "-" : s.joints[joint].name; }

}  // namespace

TEST_CASE("joint map: the CMU skeleton's roles, parts and sides") {
  const Skeleton& s = cmu();
  const JointMap m(s);
  CHECK(m.scheme() == "CMU");
  CHECK(name_of(s, m.hips()) == "Hips");
  CHECK(name_of(s, m.chest()) == "Spine1");
  CHECK(name_of(s, m.head()) == "Head");
  std::vector<std::string> spine;
  for (int j : m.spine()) spine.push_back(name_of(s, j));
  CHECK(spine == std::vector<std::string>{"LowerBack", "Spine", "Spine1"});
  for (Side side : {Side::Left, Side::Right}) {
    const std::string w = side == Side::Left ? "Left" : "Right";
    const LimbJoints& l = m.limbs(side);
    CHECK(name_of(s, l.clavicle) == w + "Shoulder");
    CHECK(name_of(s, l.shoulder) == w + "Arm");
    CHECK(name_of(s, l.elbow) == w + "ForeArm");
    CHECK(name_of(s, l.wrist) == w + "Hand");
    CHECK(name_of(s, l.hip) == w.substr(0, 1) + "HipJoint");
    CHECK(name_of(s, l.thigh) == w + "UpLeg");
    CHECK(name_of(s, l.knee) == w + "Leg");
    CHECK(name_of(s, l.ankle) == w + "Foot");
    CHECK(name_of(s, l.toe) == w + "ToeBase");
  }
  const std::map<std::string, BodyPart> parts = {{"Hips", BodyPart::Torso},
                                                 {"LowerBack", BodyPart::Torso},
                                                 {"Spine1", BodyPart::Torso},
                                                 {"Neck", BodyPart::Neck},
                                                 {"Neck1", BodyPart::Neck},
                                                 {"Head", BodyPart::Head},
                                                 {"LeftShoulder", BodyPart::Clavicle},
                                                 {"LeftArm", BodyPart::UpperArm},
                                                 {"LeftForeArm", BodyPart::Forearm},
                                                 {"LeftHand", BodyPart::Hand},
                                                 {"LeftFingerBase", BodyPart::Finger},
                                                 {"LThumb", BodyPart::Finger},
                                                 {"RHipJoint", BodyPart::Hip},
                                                 {"RightUpLeg", BodyPart::Thigh},
                                                 {"RightLeg", BodyPart::Shin},
                                                 {"RightFoot", BodyPart::Foot},
                                                 {"RightToeBase", BodyPart::Toe}};
  for (const auto& [name, part] : parts) {
    INFO(name);
    CHECK(m.part(s.find(name)) == part);
  }
  Side side;
  CHECK((m.sided(s.find("LThumb"), side) && side == Side::Left));
  CHECK((m.sided(s.find("RHipJoint"), side) && side == Side::Right));
  CHECK_FALSE(m.sided(s.find("Neck1"), side));
  CHECK_FALSE(m.sided(s.find("Hips"), side));
  const FootJoints feet = m.feet();
  CHECK(name_of(s, feet.heel[0]) == "LeftFoot");
  CHECK(name_of(s, feet.toe[1]) == "RightToeBase");
}

TEST_CASE("joint map: Mixamo names are a table of their own and map the same joints") {
  const Skeleton s = renamed([](const std::string& n) { return "mixamorig:" + n; });
  const JointMap cmu_map(cmu()), m(s);
  CHECK(m.scheme() == "Mixamo");
  CHECK(m.spine() == cmu_map.spine());
  CHECK(m.limbs(Side::Right).wrist == cmu_map.limbs(Side::Right).wrist);
  CHECK(m.limbs(Side::Left).toe == cmu_map.limbs(Side::Left).toe);
  CHECK(m.limbs(Side::Left).hip == -1);  // Mixamo rigs have no hip joint between the hips and the thigh
  CHECK(m.part(s.find("mixamorig:LHipJoint")) == BodyPart::Hip);  // placed by the hierarchy instead
}

TEST_CASE("joint map: another naming is added as a table, not as code") {
  const Skeleton s = renamed([](std::string n) {
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"Left", "Bip L "}, {"Right", "Bip R "}, {"ForeArm", "Forearm"}, {"UpLeg", "Thigh"}, {"Leg", "Calf"}})
      for (size_t at = n.find(from); at != std::string::npos; at = n.find(from, at + to.size()))
        n.replace(at, from.size(), to);
    return n;
  });
  CHECK_THROWS_AS(JointMap(s), InputError);
  const JointNaming biped{
      "Biped",          {"Hips"}, {"Head"},          {"Bip {S} Shoulder"}, {"Bip {S} Arm"},  {"Bip {S} Forearm"},
      {"Bip {S} Hand"}, {},       {"Bip {S} Thigh"}, {"Bip {S} Calf"},     {"Bip {S} Foot"}, {"Bip {S} ToeBase"}};
  const JointMap m(s, {biped});
  CHECK(m.scheme() == "Biped");
  CHECK(s.joints[m.limbs(Side::Left).elbow].name == "Bip L Forearm");
  CHECK(m.spine() == JointMap(cmu()).spine());
}

TEST_CASE("joint map: a skeleton it cannot map is refused, naming the joints it could not place") {
  const Skeleton s = renamed([](const std::string& n) { return n == "LeftForeArm" ? "LeftElbow" : n; });
  const std::string message = test::input_error_of([&] { JointMap m(s); });
  CHECK_THAT(message, Catch::Contains("left forearm (LeftForeArm)"));
  CHECK_THAT(message, Catch::Contains("closest naming: CMU"));
  CHECK_THAT(message, !Catch::Contains("right"));
}
