#include "bench_support.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "modus/io/manifest_json.hpp"

namespace modus_bench {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

void add_default_clips(modus::PlanningSession& session, const std::string& root) {
  const modus::Manifest m = modus::parse_manifest_json(read_text(root + "/assets/mocap/cmu69.json"), "cmu69.json");
  for (const modus::ManifestClip& c : m.clips) {
    modus::ImportOptions o;
    o.unit_m = m.unit_m;
    o.first_frame = c.first_frame;
    o.last_frame = c.last_frame;
    session.add_clip(c.file, c.label, read_text(root + "/" + m.data_dir + "/" + c.file), o);
  }
}

}  // namespace modus_bench
