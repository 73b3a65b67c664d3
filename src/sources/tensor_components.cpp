#include "sources/tensor_components.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"

namespace tl {
namespace {

constexpr std::array<const char*, 10> kNames = {"xx", "yy", "zz", "xy", "yx",
                                                "xz", "zx", "yz", "zy", "_"};

const char* name_of(Component c) {
  return kNames[static_cast<std::size_t>(c)];
}

constexpr char kLayouts[] =
    "3 (xx,yy,xy), 4 (xx,yy,zz,xy), 6 (xx,yy,zz,xy,yz,xz: VTK's symmetric order) or 9 (3x3 "
    "row-major)";

bool off_plane(Component c) {
  return c == Component::kXZ || c == Component::kZX || c == Component::kYZ || c == Component::kZY;
}

}  // namespace

std::string to_string(const ComponentLayout& layout) {
  std::string s;
  for (Component c : layout.order) {
    if (!s.empty()) s.push_back(',');
    s.append(name_of(c));
  }
  return s;
}

ComponentLayout parse_component_layout(const std::string& spec, const std::string& file,
                                       const std::string& where) {
  ComponentLayout layout;
  std::size_t start = 0;
  bool seen[10] = {};
  while (start <= spec.size()) {
    const std::size_t comma = spec.find(',', start);
    std::string name =
        spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    // Trim blanks and lower the case: "XX, YY, XY" is the same layout.
    const std::size_t first = name.find_first_not_of(' ');
    const std::size_t last = name.find_last_not_of(' ');
    name = first == std::string::npos ? std::string() : name.substr(first, last - first + 1);
    for (char& ch : name) ch = static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    std::size_t k = 0;
    while (k < kNames.size() && name != kNames[k]) ++k;
    if (k == kNames.size())
      throw InputError(file, where, "unknown component '" + name + "' in '" + spec + "'",
                       "name each component xx, yy, zz, xy, yx, xz, zx, yz, zy or _ (ignored), "
                       "e.g. xx,yy,xy");
    const Component c = static_cast<Component>(k);
    if (c != Component::kIgnored && seen[k])
      throw InputError(file, where, "component '" + name + "' named twice in '" + spec + "'",
                       "name each component once (use _ for values to ignore)");
    seen[k] = true;
    layout.order.push_back(c);
    layout.world_axes |= off_plane(c);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  const bool has_shear =
      seen[static_cast<int>(Component::kXY)] || seen[static_cast<int>(Component::kYX)];
  if (!seen[static_cast<int>(Component::kXX)] || !seen[static_cast<int>(Component::kYY)] ||
      !has_shear)
    throw InputError(file, where, "the layout '" + spec + "' lacks xx, yy or xy",
                     "the in-plane stress needs xx, yy and xy (or yx)");
  return layout;
}

ComponentLayout default_component_layout(int components, const std::string& file,
                                         const std::string& array) {
  using C = Component;
  switch (components) {
    case 3:
      return {{C::kXX, C::kYY, C::kXY}, false};
    case 4:
      return {{C::kXX, C::kYY, C::kZZ, C::kXY}, false};
    case 6:
      return {{C::kXX, C::kYY, C::kZZ, C::kXY, C::kYZ, C::kXZ}, true};
    case 9:
      return {{C::kXX, C::kXY, C::kXZ, C::kYX, C::kYY, C::kYZ, C::kZX, C::kZY, C::kZZ}, true};
    default:
      throw InputError(file, "array '" + array + "'",
                       "a tensor array has " + std::string(kLayouts) + " components, this one " +
                           std::to_string(components),
                       "pass --array with a tensor array, or --components naming each value");
  }
}

namespace {

double largest_magnitude(const std::vector<double>& values) {
  double m = 0;
  for (double v : values) m = std::max(m, std::abs(v));
  return m;
}

// 9 values: the symmetric 3×3, dolfinx's padded 2×2, or a refusal.
ComponentLayout checked_nine(const std::vector<double>& v, const std::string& file,
                             const std::string& array, std::string& note) {
  using C = Component;
  const double tol = 1e-6 * largest_magnitude(v);
  const std::size_t tuples = v.size() / 9;
  std::size_t worst = 0;
  double asymmetry = 0;
  bool padded = true;
  for (std::size_t t = 0; t < tuples; ++t) {
    const double* x = v.data() + 9 * t;
    const double a =
        std::max({std::abs(x[1] - x[3]), std::abs(x[2] - x[6]), std::abs(x[5] - x[7])});
    if (a > asymmetry) asymmetry = a, worst = t;
    padded &= std::abs(x[1] - x[2]) <= tol;
    for (int k = 4; k < 9; ++k) padded &= std::abs(x[k]) <= tol;
  }
  if (asymmetry <= tol) return default_component_layout(9, file, array);
  if (padded) {
    note = "components of '" + array +
           "': xx,xy,yx,yy,_,_,_,_,_ (a 2x2 tensor padded with five zeros, as dolfinx's VTKFile "
           "writes it; read as a 3x3 it would not be symmetric)";
    return {{C::kXX, C::kXY, C::kYX, C::kYY, C::kIgnored, C::kIgnored, C::kIgnored, C::kIgnored,
             C::kIgnored},
            false};
  }
  const double* x = v.data() + 9 * worst;
  throw InputError(
      file, "array '" + array + "', tuple " + std::to_string(worst),
      "the 9 values read as a 3x3 row-major tensor are not symmetric (xy = " +
          std::to_string(x[1]) + ", yx = " + std::to_string(x[3]) +
          "; xz = " + std::to_string(x[2]) + ", zx = " + std::to_string(x[6]) +
          "), so they are not a stress in that layout",
      "name the layout with --components, e.g. xx,xy,yx,yy,_,_,_,_,_ for a padded 2x2");
}

}  // namespace

ComponentLayout checked_component_layout(int components, const std::vector<double>& values,
                                         const std::string& file, const std::string& array,
                                         std::string& note) {
  note.clear();
  if (components == 9) return checked_nine(values, file, array, note);
  if (components == 4 && values.size() >= 4) {
    const double tol = 1e-6 * largest_magnitude(values);
    bool equal = true, nonzero = false;
    for (std::size_t t = 0; t + 3 < values.size(); t += 4) {
      equal &= std::abs(values[t + 1] - values[t + 2]) <= tol;
      nonzero |= std::abs(values[t + 1]) > tol;
    }
    if (equal && nonzero) {
      note = "components of '" + array +
             "': xx,xy,yx,yy (a 2x2 row-major tensor: values 2 and 3 agree on every tuple)";
      return {{Component::kXX, Component::kXY, Component::kYX, Component::kYY}, false};
    }
  }
  return default_component_layout(components, file, array);
}

std::array<double, 9> tuple_as_3x3(const double* v, const ComponentLayout& layout) {
  // xy and yx (etc.) are averaged when both are given.
  std::array<double, 9> m{0, 0, 0, 0, 0, 0, 0, 0, 0};
  std::array<double, 9> off_count{0, 0, 0, 0, 0, 0, 0, 0, 0};
  const auto add = [&](std::size_t i, std::size_t j, double x) {
    m[3 * i + j] += x, off_count[3 * i + j] += 1;
    if (i != j) m[3 * j + i] += x, off_count[3 * j + i] += 1;
  };
  for (std::size_t k = 0; k < layout.order.size(); ++k) {
    switch (layout.order[k]) {
      case Component::kXX:
        add(0, 0, v[k]);
        break;
      case Component::kYY:
        add(1, 1, v[k]);
        break;
      case Component::kZZ:
        add(2, 2, v[k]);
        break;
      case Component::kXY:
      case Component::kYX:
        add(0, 1, v[k]);
        break;
      case Component::kXZ:
      case Component::kZX:
        add(0, 2, v[k]);
        break;
      case Component::kYZ:
      case Component::kZY:
        add(1, 2, v[k]);
        break;
      case Component::kIgnored:
        break;
    }
  }
  for (std::size_t i = 0; i < 9; ++i)
    if (off_count[i] > 1) m[i] /= off_count[i];
  return m;
}

SymTensor2 tensor_from_tuple(const double* v, const ComponentLayout& layout,
                             const PlaneFrame& frame) {
  const std::array<double, 9> m = tuple_as_3x3(v, layout);
  if (!layout.world_axes) return {m[0], m[1], m[4]};
  // Eᵀ·T·E with E = [e1 e2] (T symmetric by construction).
  const double e[2][3] = {{frame.e1.x, frame.e1.y, frame.e1.z},
                          {frame.e2.x, frame.e2.y, frame.e2.z}};
  double r[2][2] = {{0, 0}, {0, 0}};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) r[a][b] += e[a][i] * m[3 * i + j] * e[b][j];
  return {r[0][0], 0.5 * (r[0][1] + r[1][0]), r[1][1]};
}

}  // namespace tl
