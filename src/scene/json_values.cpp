#include "scene/json_values.h"

#include <vector>

namespace tl {

std::optional<Vec3> read_vec3(JsonReader& r, const char* key) {
  std::vector<double> v;
  r.number_list(key, v, 3);
  if (v.empty()) return std::nullopt;
  return Vec3{v[0], v[1], v[2]};
}

}  // namespace tl
