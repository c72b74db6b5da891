#include "modus/io/graph_file.hpp"

#include <cmath>
#include <cstring>

#include "modus/core/hashing.hpp"
#include "modus/core/input_error.hpp"
#include "modus/motion/deformation.hpp"

namespace modus {
namespace {

constexpr char kMagic[8] = {'M', 'O', 'D', 'U', 'S', 'G', 'R', 'F'};

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  std::vector<uint8_t> bytes;
};

class Reader {
 public:
  Reader(const std::vector<uint8_t>& b, const std::string& source) : b_(b), source_(source) {}
  template <class T>
  T get() {
    if (pos_ + sizeof(T) > b_.size()) throw InputError(source_, 0, "graph file is truncated");
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  // A count that must be plausible for the file's size.
  uint32_t count(size_t item_bytes) {
    const uint32_t n = get<uint32_t>();
    if (static_cast<uint64_t>(n) * item_bytes > b_.size() - pos_) throw InputError(source_, 0, "graph file is corrupt");
    return n;
  }
  void expect_end() const {
    if (pos_ != b_.size()) throw InputError(source_, 0, "graph file has trailing bytes");
  }

 private:
  const std::vector<uint8_t>& b_;
  const std::string& source_;
  size_t pos_ = 0;
};

}  // namespace

uint64_t database_fingerprint(const Database& db) {
  Fnv1a h;
  auto mix = [&](const void* data, size_t n) { h.bytes(data, n); };
  // Values rounded to 1e-9 first: the same data converted by another libm (WebAssembly's)
  // may differ in the last bit of a rotation, and must still match.
  auto mix_value = [&](double v) {
    const long long q = std::llround(v * 1e9);
    mix(&q, sizeof q);
  };
  for (const Clip& c : db.clips) {
    const int frames = c.motion.frames();
    mix(&frames, sizeof frames);
    for (const Vec3& p : c.motion.root_positions) mix_value(p.x()), mix_value(p.y()), mix_value(p.z());
    for (const Quat& q : c.motion.rotations) mix_value(q.x()), mix_value(q.y()), mix_value(q.z()), mix_value(q.w());
  }
  return h.value();
}

std::vector<uint8_t> save_graph(const MotionGraph& g, const Database& db) {
  Writer w;
  for (char c : kMagic) w.put(c);
  w.put(kGraphFileVersion);
  w.put(database_fingerprint(db));
  const GraphParams& p = g.params;
  w.put(p.transition_threshold_m);
  w.put(p.window_frames);
  w.put(p.blend_frames);
  w.put(p.sample_step);
  w.put(p.deformation_quality_max_m2);
  w.put(static_cast<uint32_t>(p.deformation_angles_deg.size()));
  for (double a : p.deformation_angles_deg) w.put(a);
  const GraphStats& st = g.stats;
  w.put(st.feature_count), w.put(st.transition_candidates), w.put(st.transitions_kept);
  w.put(st.transition_error_mean_m), w.put(st.transition_error_max_m);
  w.put(st.deformations_kept), w.put(st.deformations_rejected), w.put(st.deformation_quality_mean_m2);
  for (int side = 0; side < 2; ++side) w.put(g.feet.heel[side]), w.put(g.feet.toe[side]);
  w.put(static_cast<uint32_t>(g.nodes.size()));
  for (const GraphNode& n : g.nodes) w.put(n.clip), w.put(n.frame), w.put(static_cast<int>(n.side));
  w.put(static_cast<uint32_t>(g.segments.size()));
  for (const Segment& s : g.segments) {
    w.put(s.clip);
    w.put(s.first_frame);
    w.put(s.last_frame);
    w.put(static_cast<uint32_t>(s.deformations.size()));
    for (const SegmentDeformation& d : s.deformations) w.put(d.angle_deg), w.put(d.quality_m2);
  }
  w.put(static_cast<uint32_t>(g.edges.size()));
  for (const GraphEdge& e : g.edges) {
    w.put(e.from), w.put(e.to), w.put(e.segment), w.put(e.transition_cost);
    w.put(e.entry.x), w.put(e.entry.z), w.put(e.entry.heading);
  }
  return std::move(w.bytes);
}

MotionGraph load_graph(const std::vector<uint8_t>& bytes, const std::string& source, const Database& db,
                       const BodyModel& body) {
  Reader r(bytes, source);
  for (char c : kMagic)
    if (r.get<char>() != c) throw InputError(source, 0, "not a Modus graph file");
  const uint32_t version = r.get<uint32_t>();
  if (version != kGraphFileVersion)
    throw InputError(source, 0,
                     "graph file version " + std::to_string(version) + ", this build reads version " +
                         std::to_string(kGraphFileVersion) + ": rebuild it with `modus graph --out`");
  if (r.get<uint64_t>() != database_fingerprint(db))
    throw InputError(source, 0, "the graph was built from other motion data than the clips loaded");
  MotionGraph g;
  g.fps = db.fps;
  GraphParams& p = g.params;
  p.transition_threshold_m = r.get<double>();
  p.window_frames = r.get<int>();
  p.blend_frames = r.get<int>();
  p.sample_step = r.get<int>();
  p.deformation_quality_max_m2 = r.get<double>();
  p.deformation_angles_deg.resize(r.count(sizeof(double)));
  for (double& a : p.deformation_angles_deg) a = r.get<double>();
  GraphStats& st = g.stats;
  st.feature_count = r.get<int>(), st.transition_candidates = r.get<int>(), st.transitions_kept = r.get<int>();
  st.transition_error_mean_m = r.get<double>(), st.transition_error_max_m = r.get<double>();
  st.deformations_kept = r.get<int>(), st.deformations_rejected = r.get<int>();
  st.deformation_quality_mean_m2 = r.get<double>();
  for (int side = 0; side < 2; ++side) g.feet.heel[side] = r.get<int>(), g.feet.toe[side] = r.get<int>();
  const int J = db.skeleton.size();
  auto check_joint = [&](int j) {
    if (j < 0 || j >= J) throw InputError(source, 0, "graph file names a joint the skeleton does not have");
  };
  for (int side = 0; side < 2; ++side) check_joint(g.feet.heel[side]), check_joint(g.feet.toe[side]);
  g.nodes.resize(r.count(3 * sizeof(int)));
  auto check_frames = [&](int clip, int first, int last) {
    if (clip < 0 || clip >= static_cast<int>(db.clips.size()) || first < 0 || last < first ||
        last >= db.clips[clip].motion.frames())
      throw InputError(source, 0, "graph file refers to frames the database does not have");
  };
  for (GraphNode& n : g.nodes) {
    n.clip = r.get<int>();
    n.frame = r.get<int>();
    const int side = r.get<int>();
    if (side != 0 && side != 1) throw InputError(source, 0, "graph file is corrupt (a node's foot)");
    n.side = static_cast<Side>(side);
    check_frames(n.clip, n.frame, n.frame);
  }
  g.segments.resize(r.count(3 * sizeof(int)));
  for (Segment& s : g.segments) {
    s.clip = r.get<int>();
    s.first_frame = r.get<int>();
    s.last_frame = r.get<int>();
    check_frames(s.clip, s.first_frame, s.last_frame);
    const Motion& m = db.clips[s.clip].motion;
    s.track = make_segment_track(db.skeleton, body, m, s.first_frame, s.last_frame, p.sample_step);
    const GroundPose origin = m.ground(s.first_frame);
    s.deformations.resize(r.count(2 * sizeof(double)));
    for (SegmentDeformation& d : s.deformations) {
      d.angle_deg = r.get<double>();
      d.quality_m2 = r.get<double>();
      const Motion deformed = deform_segment(m, s.first_frame, s.last_frame, deg_to_rad(d.angle_deg));
      d.track =
          make_segment_track(db.skeleton, body, deformed, 0, s.last_frame - s.first_frame, p.sample_step, &origin);
    }
  }
  g.edges.resize(r.count(3 * sizeof(int) + 4 * sizeof(double)));
  g.out_edges.assign(g.nodes.size(), {});
  for (size_t i = 0; i < g.edges.size(); ++i) {
    GraphEdge& e = g.edges[i];
    e.from = r.get<int>(), e.to = r.get<int>(), e.segment = r.get<int>();
    e.transition_cost = r.get<double>();
    e.entry.x = r.get<double>(), e.entry.z = r.get<double>(), e.entry.heading = r.get<double>();
    if (e.from < 0 || e.to < 0 || e.from >= static_cast<int>(g.nodes.size()) ||
        e.to >= static_cast<int>(g.nodes.size()) || e.segment < 0 || e.segment >= static_cast<int>(g.segments.size()))
      throw InputError(source, 0, "graph file is corrupt (an edge points outside the graph)");
    g.out_edges[e.from].push_back(static_cast<int>(i));
  }
  r.expect_end();
  return g;
}

}  // namespace modus
