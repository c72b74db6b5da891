#include "modus/viz/graph_plots.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "modus/motion/deformation.hpp"
#include "modus/viz/svg_canvas.hpp"

namespace modus {
namespace {

using Points = std::vector<std::pair<double, double>>;

// The walk the pictures show: the straight clip (else the first) from its first to its last node.
struct Walk {
  int clip = 0, first = 0, last = 0;
};

// "straight (69_01.bvh)": the clip's label and file name, without folders.
std::string clip_title(const Clip& c) {
  const size_t slash = c.name.find_last_of("/\\");
  return c.label + " (" + (slash == std::string::npos ? c.name : c.name.substr(slash + 1)) + ")";
}

Walk pick_walk(const Database& db, const MotionGraph& g) {
  Walk w;
  for (size_t c = 0; c < db.clips.size(); ++c)
    if (db.clips[c].label == "straight") w.clip = static_cast<int>(c);
  w.first = std::numeric_limits<int>::max();
  w.last = -1;
  for (const GraphNode& n : g.nodes)
    if (n.clip == w.clip) w.first = std::min(w.first, n.frame), w.last = std::max(w.last, n.frame);
  if (w.last <= w.first) w.first = 0, w.last = db.clips[w.clip].motion.frames() - 1;
  return w;
}

// Ground path of the root, or of one joint, in the walk's first ground frame, x to the right of
// the walking direction: plotted (-x, z) so that the walk goes up the page.
Points ground_path(const Skeleton& s, const Motion& m, const GroundPose& origin, int joint, bool contact_only) {
  const std::vector<Vec3> p = joint_positions(s, m);
  double lowest = std::numeric_limits<double>::max();
  for (int f = 0; f < m.frames(); ++f) lowest = std::min(lowest, p[static_cast<size_t>(f) * m.joint_count + joint].y());
  Points out;
  const GroundFrame frame(origin);
  for (int f = 0; f < m.frames(); ++f) {
    const Vec3& q = p[static_cast<size_t>(f) * m.joint_count + joint];
    if (contact_only && q.y() > lowest + 0.03) continue;
    double lx, lz;
    frame.local(q.x(), q.z(), lx, lz);
    out.push_back({-lx, lz});
  }
  return out;
}

void bounds(const Points& pts, double& x0, double& x1, double& y0, double& y1) {
  for (const auto& [x, y] : pts) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
}

std::string angle_label(double deg) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.1f°", deg);
  return b;
}

std::string fan(const Database& db, const MotionGraph& g, const Walk& w) {
  const Motion& clip = db.clips[w.clip].motion;
  const GroundPose origin = clip.ground(w.first);
  std::vector<std::pair<double, Points>> paths;
  for (int i = -5; i <= 5; ++i) {
    const double deg = 0.2 * i;
    paths.push_back(
        {deg, ground_path(db.skeleton, deform_segment(clip, w.first, w.last, deg_to_rad(deg)), origin, 0, false)});
  }
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& p : paths) bounds(p.second, x0, x1, y0, y1);
  SvgCanvas svg(520, 640);
  svg.text(20, 28, "Deformation fan: ground root path of " + clip_title(db.clips[w.clip]), 15);
  svg.text(20, 48, "green original, blue negative, red positive angles, -1 to +1 degree in 0.2 steps", 12, "#556");
  svg.set_view(x0 - 0.05, x1 + 0.05, y0 - 0.05, y1 + 0.05, 40, 70, 440, 540);
  for (const auto& [deg, p] : paths)
    svg.polyline(p,
                 deg == 0.0 ? "#1a9a3a"
                 : deg < 0  ? "#2a5bd7"
                            : "#d73a2a",
                 deg == 0.0 ? 2.5 : 1.2, deg == 0.0 ? 1 : 0.8);
  svg.text(
      260, 630,
      "configured angles: " +
          [&] {
            std::string s;
            for (double a : g.params.deformation_angles_deg) s += angle_label(a) + " ";
            return s;
          }(),
      12, "#556", "middle");
  return svg.str();
}

std::string foot_drift(const Database& db, const MotionGraph& g, const Walk& w) {
  const Motion& clip = db.clips[w.clip].motion;
  // Three steps: from the walk's first node to its fourth.
  std::vector<int> frames;
  for (const GraphNode& n : g.nodes)
    if (n.clip == w.clip) frames.push_back(n.frame);
  std::sort(frames.begin(), frames.end());
  const int last = frames.size() > 3 ? frames[3] : w.last;
  const GroundPose origin = clip.ground(w.first);
  SvgCanvas svg(760, 560);
  svg.text(20, 28, "Foot drift of deformed steps (three steps of " + clip_title(db.clips[w.clip]) + ")", 15);
  svg.text(20, 48, "ground projections on contact: red original, green +0.5 degree, blue +1.0 degree", 12, "#556");
  const struct {
    const char* name;
    int joint;
    double left;
  } panels[2] = {{"heel", g.feet.heel[0], 20}, {"toe", g.feet.toe[0], 390}};
  for (const auto& panel : panels) {
    std::vector<std::pair<std::string, Points>> sets;
    const std::pair<double, const char*> angles[3] = {{0.0, "#d73a2a"}, {0.5, "#1a9a3a"}, {1.0, "#2a5bd7"}};
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const auto& [deg, color] : angles) {
      sets.push_back({color, ground_path(db.skeleton, deform_segment(clip, w.first, last, deg_to_rad(deg)), origin,
                                         panel.joint, true)});
      bounds(sets.back().second, x0, x1, y0, y1);
    }
    svg.rect_px(panel.left, 70, 350, 460, "#fafbfc", "#dde");
    svg.text(panel.left + 10, 90, std::string("left ") + panel.name, 13);
    svg.set_view(x0 - 0.03, x1 + 0.03, y0 - 0.03, y1 + 0.03, panel.left + 10, 100, 330, 420);
    for (const auto& [color, pts] : sets)
      for (const auto& [x, y] : pts) svg.dot(x, y, 2.2, color);
  }
  return svg.str();
}

std::string graph_picture(const Database& db, const MotionGraph& g) {
  const double row = 60, left = 150, width = 720;
  double longest = 0;
  for (const Clip& c : db.clips) longest = std::max(longest, (c.motion.frames() - 1) / c.motion.fps);
  SvgCanvas svg(left + width + 30, 80 + row * db.clips.size() + 40);
  svg.text(20, 28,
           "Motion graph: " + std::to_string(g.nodes.size()) + " nodes (foot landings: orange left, blue right), " +
               std::to_string(g.edges.size()) + " edges",
           15);
  svg.text(20, 48, "clips as time lines; arcs are transitions, darker for closer poses", 12, "#556");
  auto x_of = [&](int clip, int frame) { return left + width * (frame / db.clips[clip].motion.fps) / longest; };
  auto y_of = [&](int clip) { return 90 + row * clip; };
  // Pixel coordinates straight through: a unit view.
  svg.set_view(0, left + width + 30, -(80 + row * db.clips.size() + 40), 0, 0, 0, left + width + 30,
               80 + row * db.clips.size() + 40);
  for (size_t c = 0; c < db.clips.size(); ++c) {
    svg.text(20, y_of(static_cast<int>(c)) + 4, db.clips[c].label, 13);
    svg.polyline({{left, -y_of(static_cast<int>(c))},
                  {x_of(static_cast<int>(c), db.clips[c].motion.frames() - 1), -y_of(static_cast<int>(c))}},
                 "#ccd", 3);
  }
  for (const GraphEdge& e : g.edges) {
    if (!e.is_transition()) continue;
    const GraphNode& a = g.nodes[e.from];
    const Segment& s = g.segments[e.segment];
    const double shade = 1.0 - e.transition_cost / g.params.transition_threshold_m;
    svg.arc(x_of(a.clip, a.frame), -y_of(a.clip), x_of(s.clip, s.first_frame), -y_of(s.clip), 18, "#335", 0.8,
            0.08 + 0.3 * shade);
  }
  for (const GraphNode& n : g.nodes)
    svg.dot(x_of(n.clip, n.frame), -y_of(n.clip), 4.5, n.side == Side::Left ? "#ee8c4d" : "#4d9fcc");
  return svg.str();
}

}  // namespace

GraphPlots make_graph_plots(const Database& db, const MotionGraph& g) {
  const Walk w = pick_walk(db, g);
  return {fan(db, g, w), foot_drift(db, g, w), graph_picture(db, g)};
}

}  // namespace modus
