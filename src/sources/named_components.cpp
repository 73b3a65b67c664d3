#include "sources/named_components.h"

#include <algorithm>
#include <array>
#include <map>
#include <optional>

#include "core/error.h"

namespace tl {
namespace {

std::string lower_case(std::string name) {
  for (char& c : name) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return name;
}

// The six components in VTK's symmetric order (xx yy zz xy yz xz), with the 11-22-12 names.
constexpr std::array<const char*, 6> kLetters = {"xx", "yy", "zz", "xy", "yz", "xz"};
constexpr std::array<const char*, 6> kDigits = {"11", "22", "33", "12", "23", "13"};

// Component arrays found for one prefix, by slot (0–5 for letters/digits; 0… for _k).
struct Group {
  std::map<int, const VtkArray*> slots;
  bool indexed = false;  // stress_0, stress_1, …
  bool on_cells = false;
  std::string prefix;
};

// The tensor array made of a group's arrays (nullopt when the group is not a whole tensor).
std::optional<VtkArray> build(const Group& g, const std::string& name) {
  std::vector<const VtkArray*> order;
  if (g.indexed) {
    const int k = static_cast<int>(g.slots.size());
    if ((k != 3 && k != 4 && k != 6 && k != 9) || g.slots.rbegin()->first != k - 1)
      return std::nullopt;
    for (const auto& [slot, a] : g.slots) order.push_back(a);
  } else if (g.slots.size() == 6) {
    for (int s = 0; s < 6; ++s) order.push_back(g.slots.at(s));
  } else if (g.slots.count(0) && g.slots.count(1) && g.slots.count(3)) {
    order = {g.slots.at(0), g.slots.at(1), g.slots.at(3)};
  } else {
    return std::nullopt;
  }
  const std::size_t n = order.front()->values.size();
  for (const VtkArray* a : order)
    if (a->values.size() != n) return std::nullopt;
  VtkArray out{name, static_cast<int>(order.size()), std::vector<double>(n * order.size())};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < order.size(); ++k)
      out.values[i * order.size() + k] = order[k]->values[i];
  return out;
}

std::string joined_names(const std::vector<const VtkArray*>& arrays) {
  std::string s;
  for (const VtkArray* a : arrays) s += (s.empty() ? "" : ", ") + a->name;
  return s;
}

// Splits a name into prefix and component slot, e.g. "stress_xy" → ("stress", 3).
bool split_component_name(const std::string& name, std::string& prefix, int& slot, bool& indexed) {
  const std::string n = lower_case(name);
  for (int s = 0; s < 6; ++s)
    for (const char* suffix : {kLetters[s], kDigits[s]}) {
      if (n.size() > 2 && n.compare(n.size() - 2, 2, suffix) == 0) {
        prefix = n.substr(0, n.size() - 2);
        if (!prefix.empty() && (prefix.back() == '_' || prefix.back() == '-')) prefix.pop_back();
        slot = s, indexed = false;
        return !prefix.empty();
      }
    }
  const std::size_t underscore = n.rfind('_');
  if (underscore == std::string::npos || underscore + 1 >= n.size() || underscore == 0)
    return false;
  if (!std::all_of(n.begin() + static_cast<long>(underscore) + 1, n.end(),
                   [](char c) { return c >= '0' && c <= '9'; }) ||
      n.size() - underscore - 1 > 1)
    return false;
  prefix = n.substr(0, underscore), slot = n.back() - '0', indexed = true;
  return true;
}

}  // namespace

bool names_strain(const std::string& name) {
  const std::string n = lower_case(name);
  return n.find("strain") != std::string::npos || n.rfind("eps", 0) == 0;
}

bool names_stress(const std::string& name) {
  if (names_strain(name)) return false;
  const std::string n = lower_case(name);
  return n == "s" || n.find("stress") != std::string::npos || n.find("sigma") != std::string::npos;
}

bool names_component_arrays(const std::string& components) {
  return components.find('=') != std::string::npos;
}

std::string join_named_components(VtkDataset& ds, const std::string& spec,
                                  const std::string& file) {
  Group g;
  std::vector<const VtkArray*> used;
  std::size_t start = 0;
  bool any_cells = false, any_points = false;
  while (start <= spec.size()) {
    const std::size_t comma = std::min(spec.find(',', start), spec.size());
    const std::string item = spec.substr(start, comma - start);
    const std::size_t eq = item.find('=');
    const auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(' '));
      s.erase(s.find_last_not_of(' ') + 1);
      return s;
    };
    const std::string component = lower_case(trim(item.substr(0, eq))),
                      array = eq == std::string::npos ? "" : trim(item.substr(eq + 1));
    const auto slot = std::find(kLetters.begin(), kLetters.end(), component) - kLetters.begin();
    if (eq == std::string::npos || slot == 6 || array.empty())
      throw InputError(file, "components '" + spec + "'",
                       "'" + item +
                           "' is not COMPONENT=ARRAY with a component of xx, yy, zz, "
                           "xy, yz, xz",
                       "name each component's array, e.g. xx=S11,yy=S22,xy=S12");
    const VtkArray* found = nullptr;
    for (const auto* arrays : {&ds.point_arrays, &ds.cell_arrays})
      for (const VtkArray& a : *arrays)
        if (!found && a.name == array && a.components == 1) {
          found = &a;
          (arrays == &ds.cell_arrays ? any_cells : any_points) = true;
        }
    if (!found) {
      std::string scalars;
      for (const auto* arrays : {&ds.point_arrays, &ds.cell_arrays})
        for (const VtkArray& a : *arrays)
          if (a.components == 1) scalars += (scalars.empty() ? "" : ", ") + a.name;
      throw InputError(file, "components '" + spec + "'", "no scalar array named '" + array + "'",
                       "name arrays the file has: " + (scalars.empty() ? "none" : scalars));
    }
    g.slots[static_cast<int>(slot)] = found;
    used.push_back(found);
    start = comma + 1;
  }
  if (any_cells && any_points)
    throw InputError(file, "components '" + spec + "'", "the arrays mix point and cell data",
                     "name point arrays only, or cell arrays only");
  const std::string name = "stress (joined)";
  std::optional<VtkArray> joined = build(g, name);
  if (!joined)
    throw InputError(file, "components '" + spec + "'",
                     "the arrays do not make a tensor (they need xx, yy and xy, or all six, of "
                     "one length)",
                     "name xx, yy and xy (and zz, yz, xz for a 3-D tensor)");
  ds.notes.push_back("tensor joined from the arrays " + joined_names(used));     // before: `used`
  (any_cells ? ds.cell_arrays : ds.point_arrays).push_back(std::move(*joined));  // points in
  return name;
}

void join_recognised_components(VtkDataset& ds) {
  for (const auto* arrays : {&ds.point_arrays, &ds.cell_arrays})
    for (const VtkArray& a : *arrays)
      if (a.components > 1 && names_stress(a.name)) return;  // a tensor array is there
  for (auto* arrays : {&ds.point_arrays, &ds.cell_arrays}) {
    std::map<std::pair<std::string, bool>, Group> groups;
    for (const VtkArray& a : *arrays) {
      std::string prefix;
      int slot = 0;
      bool indexed = false;
      if (a.components != 1 || !split_component_name(a.name, prefix, slot, indexed)) continue;
      if (!names_stress(prefix)) continue;
      Group& g = groups[{prefix, indexed}];
      g.prefix = prefix, g.indexed = indexed;
      g.slots.emplace(slot, &a);
    }
    std::vector<std::pair<VtkArray, std::vector<const VtkArray*>>> built;
    for (const auto& [key, g] : groups)
      if (auto joined = build(g, g.prefix)) {
        std::vector<const VtkArray*> used;
        for (const auto& [slot, a] : g.slots) used.push_back(a);
        built.emplace_back(std::move(*joined), used);
      }
    if (built.size() != 1) continue;  // none, or several: the user names them
    const std::string note = "tensor '" + built.front().first.name + "' joined from the " +
                             (arrays == &ds.cell_arrays ? "cell" : "point") + " arrays " +
                             joined_names(built.front().second);
    arrays->push_back(std::move(built.front().first));
    ds.notes.push_back(note);
    return;
  }
}

}  // namespace tl
