// Database manifests (assets/mocap/*.json): which clips, their labels and frame ranges.
#pragma once

#include <string>
#include <vector>

namespace modus {

struct ManifestClip {
  std::string file;
  std::string label;
  int first_frame = -1;
  int last_frame = -1;
};

struct Manifest {
  std::string database;
  std::string data_dir;  // relative to the repository root
  double unit_m = 0.0;
  std::vector<ManifestClip> clips;
};

Manifest parse_manifest_json(const std::string& text, const std::string& source);

}  // namespace modus
