#include "modus/world/scene.hpp"

namespace modus {

bool Scene::inside_bounds(double x, double z, double margin) const {
  if (!has_bounds) return true;
  return x >= min_x + margin && x <= max_x - margin && z >= min_z + margin && z <= max_z - margin;
}

}  // namespace modus
