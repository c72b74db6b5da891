// The character library: one actor's clips and everything built from them once, shared by any
// number of plans and never changed by them: the motion graph, the joint map, the collision
// body, the manipulation skills' view of the body and the foot-slide meter.
#pragma once

#include <functional>
#include <memory>

#include "modus/body/body_model.hpp"
#include "modus/body/joint_map.hpp"
#include "modus/body/manipulation_body.hpp"
#include "modus/graph/motion_graph.hpp"
#include "modus/motion/database.hpp"
#include "modus/motion/foot_slide_meter.hpp"

namespace modus {

class CharacterLibrary {
 public:
  // Builds the motion graph of the clips. Throws InputError when the skeleton cannot be mapped
  // or the clips give no graph.
  static std::shared_ptr<const CharacterLibrary> build(Database database, const GraphParams& params = {});
  // With a graph made another way (read from a graph file), given the database, its joints and
  // the body.
  using GraphMaker =
      std::function<MotionGraph(const Database& database, const JointMap& joints, const BodyModel& body)>;
  static std::shared_ptr<const CharacterLibrary> with_graph(Database database, const GraphMaker& make);

  CharacterLibrary(const CharacterLibrary&) = delete;
  CharacterLibrary& operator=(const CharacterLibrary&) = delete;

  const Database& database() const { return database_; }
  const Skeleton& skeleton() const { return database_.skeleton; }
  const JointMap& joints() const { return joints_; }
  const BodyModel& body() const { return body_; }
  const MotionGraph& graph() const { return graph_; }
  const ManipulationBody& manipulation_body() const { return *manipulation_; }
  const FootSlideMeter& foot_slide_meter() const { return meter_; }
  double fps() const { return graph_.fps; }
  // How long building (or loading) the graph and the rest took, milliseconds.
  double build_ms() const { return build_ms_; }
  // Foot sliding over every frame of the clips: the yardstick for plans.
  double source_foot_slide_mps() const { return source_slide_mps_; }

 private:
  CharacterLibrary(Database database, const GraphMaker& make);

  Database database_;
  JointMap joints_;
  BodyModel body_;
  MotionGraph graph_;
  FootSlideMeter meter_;
  std::unique_ptr<ManipulationBody> manipulation_;  // refers to the members above
  double build_ms_ = 0.0, source_slide_mps_ = 0.0;
};

}  // namespace modus
