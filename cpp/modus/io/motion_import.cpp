#include "modus/io/motion_import.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modus/core/input_error.hpp"

namespace modus {
namespace {

bool is_rotation(Channel c) { return c == Channel::Xrotation || c == Channel::Yrotation || c == Channel::Zrotation; }

// Rest-pose height of the skeleton in file units (end sites included).
double rest_height(const Skeleton& s) {
  std::vector<Vec3> p(s.size());
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (int i = 0; i < s.size(); ++i) {
    p[i] = s.joints[i].parent < 0 ? s.joints[i].offset : p[s.joints[i].parent] + s.joints[i].offset;
    lo = std::min(lo, p[i].y());
    hi = std::max(hi, p[i].y());
    if (s.joints[i].has_end_site) {
      lo = std::min(lo, p[i].y() + s.joints[i].end_site.y());
      hi = std::max(hi, p[i].y() + s.joints[i].end_site.y());
    }
  }
  return hi - lo;
}

// The common unit that makes the skeleton closest to an adult's height.
double guess_unit(const Skeleton& s) {
  const double height = rest_height(s);
  if (!(height > 0.0)) return 1.0;
  const double units[] = {1.0, 0.01, 0.001, 0.0254, 0.056444};
  double best = 1.0, best_error = std::numeric_limits<double>::max();
  for (double u : units) {
    const double e = std::abs(std::log(height * u / 1.7));
    if (e < best_error) best = u, best_error = e;
  }
  return best;
}

// Fraction of rotation values of a frame that are exactly zero.
double zero_rotation_fraction(const BvhFile& f, int frame) {
  const double* v = f.values.data() + static_cast<size_t>(frame) * f.channel_count();
  int zeros = 0, total = 0;
  for (const auto& channels : f.channels)
    for (Channel c : channels) {
      if (is_rotation(c)) total++, zeros += (*v == 0.0);
      ++v;
    }
  return total ? static_cast<double>(zeros) / total : 0.0;
}

// Keeps every k-th frame when the source rate is a whole multiple of the target (cgspeed's
// .0083333 s is 120 Hz within 0.1 %), else interpolates.
Motion to_frame_rate(const Motion& raw, double fps) {
  const double ratio = raw.fps / fps;
  const double step = std::round(ratio);
  if (step < 1.0 || std::abs(ratio - step) > 1e-3 * ratio) return resample(raw, fps);
  Motion m;
  m.fps = fps;
  m.joint_count = raw.joint_count;
  for (int f = 0; f < raw.frames(); f += static_cast<int>(step)) m.push_frame(raw.root_positions[f], raw.pose(f));
  return m;
}

}  // namespace

Quat euler_to_quat(const std::vector<Channel>& channels, const double* values) {
  Quat q = Quat::Identity();
  for (size_t i = 0; i < channels.size(); ++i) {
    const double a = deg_to_rad(values[i]);
    switch (channels[i]) {
      case Channel::Xrotation:
        q = q * Quat(Eigen::AngleAxisd(a, Vec3::UnitX()));
        break;
      case Channel::Yrotation:
        q = q * Quat(Eigen::AngleAxisd(a, Vec3::UnitY()));
        break;
      case Channel::Zrotation:
        q = q * Quat(Eigen::AngleAxisd(a, Vec3::UnitZ()));
        break;
      default:
        break;
    }
  }
  return q.normalized();
}

ImportedMotion import_bvh(const BvhFile& file, const ImportOptions& options, const std::string& source) {
  ImportedMotion out;
  const int n = file.channel_count();
  for (int j = 1; j < file.skeleton.size(); ++j)
    for (Channel c : file.channels[j])
      if (!is_rotation(c))
        throw InputError(
            source, 0,
            "joint '" + file.skeleton.joints[j].name + "' has position channels; only the root may translate");
  if (file.frames < 2) throw InputError(source, file.first_motion_line, "fewer than two frames of motion");

  // cgspeed files start with a reference pose (mostly exact zeros): drop it.
  int first = options.first_frame;
  if (first < 0) {
    first = (file.frames > 2 && zero_rotation_fraction(file, 0) > 0.7 && zero_rotation_fraction(file, 1) < 0.5) ? 1 : 0;
  }
  const int last = options.last_frame < 0 ? file.frames - 1 : options.last_frame;
  if (first >= file.frames || last >= file.frames || last - first < 1)
    throw InputError(source, 0,
                     "frame range " + std::to_string(first) + ".." + std::to_string(last) +
                         " is not inside the file's " + std::to_string(file.frames) + " frames");
  out.dropped_reference_frame = first == 1 && options.first_frame < 0;

  out.unit_m = options.unit_m > 0.0 ? options.unit_m : guess_unit(file.skeleton);
  out.skeleton = file.skeleton;
  for (Joint& j : out.skeleton.joints) {
    j.offset *= out.unit_m;
    j.end_site *= out.unit_m;
  }

  // A frame whose rotations are all exactly zero inside the motion is a capture glitch:
  // repair it from its neighbours and say so.
  std::vector<double> values(file.values.begin() + static_cast<std::ptrdiff_t>(first) * n,
                             file.values.begin() + static_cast<std::ptrdiff_t>(last + 1) * n);
  const int frames = last - first + 1;
  for (int f = 0; f < frames; ++f) {
    if (zero_rotation_fraction(file, first + f) < 0.999) continue;
    const int a = f > 0 ? f - 1 : f + 1, b = f + 1 < frames ? f + 1 : f - 1;
    for (int c = 0; c < n; ++c) values[static_cast<size_t>(f) * n + c] = 0.5 * (values[a * n + c] + values[b * n + c]);
    out.warnings.push_back(source + ":" + std::to_string(file.first_motion_line + first + f) + ": frame " +
                           std::to_string(first + f) + " is all zeros (a capture glitch); repaired by interpolation");
  }

  Motion raw;
  raw.fps = 1.0 / file.frame_time;
  raw.joint_count = file.skeleton.size();
  raw.resize(frames);
  for (int f = 0; f < frames; ++f) {
    const double* v = values.data() + static_cast<size_t>(f) * n;
    for (int j = 0; j < raw.joint_count; ++j) {
      const auto& channels = file.channels[j];
      if (j == 0) {
        Vec3 p = file.skeleton.joints[0].offset;
        for (size_t c = 0; c < channels.size(); ++c) {
          if (channels[c] == Channel::Xposition) p.x() += v[c];
          if (channels[c] == Channel::Yposition) p.y() += v[c];
          if (channels[c] == Channel::Zposition) p.z() += v[c];
        }
        raw.root_positions[f] = p * out.unit_m;
      }
      raw.pose(f)[j] = euler_to_quat(channels, v);
      v += channels.size();
    }
  }
  // The root offset is folded into the root position.
  out.skeleton.joints[0].offset = Vec3::Zero();
  out.motion = to_frame_rate(raw, options.fps);
  return out;
}

BvhFile export_bvh(const Skeleton& skeleton, const Motion& motion) {
  BvhFile file;
  file.skeleton = skeleton;
  const std::vector<Channel> zyx = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
  for (int j = 0; j < skeleton.size(); ++j) {
    std::vector<Channel> c;
    if (j == 0) c = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    c.insert(c.end(), zyx.begin(), zyx.end());
    file.channels.push_back(c);
  }
  file.frame_time = 1.0 / motion.fps;
  file.frames = motion.frames();
  file.values.reserve(static_cast<size_t>(file.frames) * file.channel_count());
  for (int f = 0; f < motion.frames(); ++f) {
    const Vec3& p = motion.root_positions[f];
    file.values.insert(file.values.end(), {p.x(), p.y(), p.z()});
    for (int j = 0; j < skeleton.size(); ++j) {
      // R = Rz(a) Ry(b) Rx(c): Eigen's eulerAngles(2, 1, 0) gives (a, b, c).
      const Vec3 e = motion.pose(f)[j].toRotationMatrix().eulerAngles(2, 1, 0);
      file.values.insert(file.values.end(), {rad_to_deg(e[0]), rad_to_deg(e[1]), rad_to_deg(e[2])});
    }
  }
  return file;
}

void add_bvh_clip(Database& db, const std::string& name, const std::string& label, const std::string& bvh_text,
                  const ImportOptions& options) {
  ImportedMotion imported = import_bvh(parse_bvh(bvh_text, name), options, name);
  db.add(name, label, imported.skeleton, std::move(imported.motion), imported.warnings);
}

}  // namespace modus
