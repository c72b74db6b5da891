#include "modus/io/manifest_json.hpp"

#include <limits>

#include "modus/io/json_document.hpp"

namespace modus {

Manifest parse_manifest_json(const std::string& text, const std::string& source) {
  const JsonDocument doc(text, source);
  const JsonFields top(doc);
  Manifest m;
  m.database = top.text("database", "");
  m.data_dir = top.text("data_dir", "");
  m.unit_m = top.has("unit_m") ? top.positive("unit_m", 0.0) : 0.0;
  const nlohmann::json& clips = top.array("clips");
  if (clips.empty()) top.fail("clips", "must be a non-empty array");
  constexpr int kLast = std::numeric_limits<int>::max();
  for (size_t i = 0; i < clips.size(); ++i) {
    const JsonFields c(doc, clips[i], "clips[" + std::to_string(i) + "]");
    ManifestClip clip;
    clip.file = c.text("file");
    clip.label = c.text("label", clip.file);
    clip.first_frame = c.integer("first_frame", -1, -1, kLast);
    clip.last_frame = c.integer("last_frame", -1, -1, kLast);
    m.clips.push_back(clip);
  }
  return m;
}

}  // namespace modus
