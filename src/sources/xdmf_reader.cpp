#include "sources/xdmf_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

#include "core/error.h"
#include "sources/hdf5_data.h"
#include "sources/pvtu_reader.h"
#include "sources/time_steps.h"
#include "sources/vtk_cells.h"
#include "sources/xml_lite.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

std::string at_line(const XmlElement& e) {
  return "<" + e.name + "> (line " + std::to_string(e.line) + ")";
}

std::string attribute_or(const XmlElement& e, const char* key, const char* fallback) {
  const std::string* v = e.attribute(key);
  return v ? *v : fallback;
}

std::string trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

// One step of the XPath subset: a name (or *), then predicates.
struct PathStep {
  std::string name;
  std::vector<std::string> predicates;  // without the brackets
  bool descendants = false;             // after "//": any depth below, not only children
};

std::vector<PathStep> parse_path(const std::string& path) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  bool descendants = false;
  while (i < path.size()) {
    if (path[i] == '/') {
      descendants = i + 1 < path.size() && path[i + 1] == '/';
      i += descendants ? 2 : 1;
      continue;
    }
    PathStep step;
    step.descendants = descendants;
    descendants = false;
    while (i < path.size() && path[i] != '/' && path[i] != '[') step.name += path[i++];
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) return {};
      step.predicates.push_back(path.substr(i + 1, close - i - 1));
      i = close + 1;
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

// Does `e` pass the predicate (other than a position)? [@k='v'] or [self::A or self::B].
bool passes(const XmlElement& e, const std::string& predicate) {
  if (predicate.rfind("@", 0) == 0) {
    const std::size_t eq = predicate.find('=');
    if (eq == std::string::npos) return e.attribute(predicate.substr(1)) != nullptr;
    std::string value = trimmed(predicate.substr(eq + 1));
    if (value.size() >= 2 && (value.front() == '\'' || value.front() == '"'))
      value = value.substr(1, value.size() - 2);
    const std::string* v = e.attribute(trimmed(predicate.substr(1, eq - 1)));
    return v && *v == value;
  }
  std::size_t at = 0;
  while ((at = predicate.find("self::", at)) != std::string::npos) {
    at += 6;
    std::size_t end = at;
    while (end < predicate.size() && !std::isspace(static_cast<unsigned char>(predicate[end])) &&
           predicate[end] != ')')
      ++end;
    if (predicate.compare(at, end - at, e.name) == 0) return true;
  }
  return false;
}

// The elements an absolute path selects, from the document's root.
std::vector<const XmlElement*> select(const XmlElement& root, const std::vector<PathStep>& steps) {
  XmlElement top;  // stands for the document node, whose one child is the root
  std::vector<const XmlElement*> current = {&top}, next;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    next.clear();
    for (const XmlElement* node : current) {
      std::vector<const XmlElement*> matched;
      const auto consider = [&](const XmlElement& c) {
        if (steps[s].name == "*" || c.name == steps[s].name) matched.push_back(&c);
      };
      // Children, or with "//" every element below (depth-first, document order).
      const auto below = [&](const XmlElement& e, auto& self) -> void {
        consider(e);
        if (steps[s].descendants)
          for (const auto& c : e.children) self(*c, self);
      };
      if (node == &top)
        below(root, below);
      else
        for (const auto& c : node->children) below(*c, below);
      for (const std::string& p : steps[s].predicates) {
        int position = 0;
        const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), position);
        if (ec == std::errc() && end == p.data() + p.size()) {
          matched = position >= 1 && static_cast<std::size_t>(position) <= matched.size()
                        ? std::vector<const XmlElement*>{matched[position - 1]}
                        : std::vector<const XmlElement*>{};
          continue;
        }
        std::erase_if(matched, [&](const XmlElement* m) { return !passes(*m, p); });
      }
      next.insert(next.end(), matched.begin(), matched.end());
    }
    current.swap(next);
  }
  return current;
}

// A Uniform grid at one time.
struct TimedGrid {
  std::optional<double> time;
  const XmlElement* grid;
};

class XdmfReader {
 public:
  XdmfReader(const std::vector<char>& bytes, const std::string& file)
      : file_(file), doc_(parse_xml(bytes, file)), h5_(file), bytes_(bytes.size()) {
    dir_ = fs::path(file).parent_path();
  }

  VtkDataset read(const std::string& wanted_time);

 private:
  const std::string& file_;
  XmlDocument doc_;
  Hdf5Files h5_;
  std::size_t bytes_;
  fs::path dir_;

  [[noreturn]] void fail(const XmlElement& e, const std::string& what,
                         const std::string& fix = "") const {
    throw InputError(file_, at_line(e), what, fix.empty() ? "the XDMF file is malformed" : fix);
  }
  std::optional<double> time_of(const XmlElement& grid) const;
  void collect(const XmlElement& grid, std::optional<double> time, int depth,
               std::vector<TimedGrid>& out) const;
  const XmlElement* part_of(const XmlElement& grid, const char* element) const;
  std::vector<double> data(const XmlElement& parent, std::vector<std::size_t>& dims,
                           std::size_t item = 0);
  void read_geometry(const XmlElement& geometry, VtkDataset& ds);
  void read_topology(const XmlElement& topology, VtkDataset& ds);
  void read_attributes(const XmlElement& grid, VtkDataset& ds, std::vector<std::string>& read);
  VtkDataset read_part(const std::vector<const XmlElement*>& grids);
  std::string describe_grids() const;
};

std::optional<double> XdmfReader::time_of(const XmlElement& grid) const {
  const XmlElement* t = grid.child("Time");
  if (!t) return std::nullopt;
  const auto v = t->number_attribute("Value");
  double time = 0;
  if (!v)
    fail(*t, "a <Time> without a Value (time lists are not read)",
         "give each grid of the collection its own <Time Value=\"...\"/>");
  const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), time);
  if (ec != std::errc() || end != v->data() + v->size() || !std::isfinite(time))
    fail(*t, "Time Value '" + std::string(*v) + "' is not a number");
  return time;
}

void XdmfReader::collect(const XmlElement& grid, std::optional<double> time, int depth,
                         std::vector<TimedGrid>& out) const {
  if (depth > 8) fail(grid, "grids nested more than eight deep");
  const std::string type = attribute_or(grid, "GridType", "Uniform");
  if (const auto own = time_of(grid)) time = own;
  if (type == "Uniform") {
    out.push_back({time, &grid});
    return;
  }
  if (type != "Collection")
    fail(grid, "GridType \"" + type + "\" is not read", "write Uniform grids or Collections");
  for (const XmlElement* child : grid.children_named("Grid")) collect(*child, time, depth + 1, out);
}

// The grid's own Topology or Geometry, or the one its xi:include names.
const XmlElement* XdmfReader::part_of(const XmlElement& grid, const char* element) const {
  if (const XmlElement* own = grid.child(element)) return own;
  for (const auto& child : grid.children) {
    // XInclude's element under whatever prefix the writer bound (dolfinx xi:, meshio ns0:).
    const std::string& n = child->name;
    if (n != "include" && (n.size() < 8 || n.compare(n.size() - 8, 8, ":include") != 0)) continue;
    const XmlElement* include = child.get();
    if (include->attribute("href"))
      fail(*include, "an xi:include of another file", "keep the mesh in the same XDMF file");
    const std::string pointer = attribute_or(*include, "xpointer", "");
    const std::size_t open = pointer.find('('), close = pointer.rfind(')');
    if (pointer.rfind("xpointer(", 0) != 0 || close == std::string::npos)
      fail(*include, "xpointer '" + pointer + "' is not of the form xpointer(/path)");
    for (const XmlElement* e :
         select(*doc_.root, parse_path(pointer.substr(open + 1, close - open - 1))))
      if (e->name == element) return e;
  }
  return nullptr;
}

// The numbers of the parent's `item`-th DataItem, its shape in `dims`.
std::vector<double> XdmfReader::data(const XmlElement& parent, std::vector<std::size_t>& dims,
                                     std::size_t item) {
  const auto items = parent.children_named("DataItem");
  if (items.size() <= item) fail(parent, "missing <DataItem>");
  const XmlElement& d = *items[item];
  if (d.attribute("Reference") || attribute_or(d, "ItemType", "Uniform") != "Uniform")
    fail(d, "a DataItem by reference or of ItemType " + attribute_or(d, "ItemType", "?"),
         "write the data items in place (Uniform)");
  dims.clear();
  std::size_t count = 1;
  const std::string dim_text = attribute_or(d, "Dimensions", "");
  for (const char* p = dim_text.c_str(); *p;) {
    char* end = nullptr;
    const long long n = std::strtoll(p, &end, 10);
    if (end == p) break;
    if (n < 0 || static_cast<unsigned long long>(n) > (1ull << 40)) fail(d, "bad Dimensions");
    dims.push_back(static_cast<std::size_t>(n)), count *= static_cast<std::size_t>(n);
    p = end;
  }
  if (dims.empty()) fail(d, "a DataItem without Dimensions");
  const std::string format = attribute_or(d, "Format", "XML");
  if (format == "HDF") {
    const std::string text = trimmed(d.text);
    const std::size_t colon = text.find(":/");
    if (colon == std::string::npos) fail(d, "HDF data '" + text + "' is not FILE.h5:/dataset");
    const fs::path h5 = fs::path(text.substr(0, colon));
    const Hdf5Array a = h5_.read((h5.is_relative() ? dir_ / h5 : h5).lexically_normal().string(),
                                 text.substr(colon + 1), at_line(d), std::size_t{1} << 34);
    if (a.values.size() != count)
      fail(d, "Dimensions say " + std::to_string(count) + " values, " + text + " holds " +
                  std::to_string(a.values.size()));
    return a.values;
  }
  if (format != "XML")
    fail(d, "Format \"" + format + "\" is not read", "write the heavy data as HDF or XML");
  if (count > bytes_) fail(d, "Dimensions hold more values than the file");
  std::vector<double> values;
  values.reserve(count);
  const char* p = d.text.data();
  const char* end = p + d.text.size();
  while (true) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p == end) break;
    double v = 0;
    const auto [q, ec] = std::from_chars(p, end, v);
    if (ec != std::errc()) fail(d, "a value that is not a number in the XML data");
    values.push_back(v), p = q;
  }
  if (values.size() != count)
    fail(d, "Dimensions say " + std::to_string(count) + " values, the data holds " +
                std::to_string(values.size()));
  return values;
}

void XdmfReader::read_geometry(const XmlElement& g, VtkDataset& ds) {
  const std::string type = attribute_or(g, "GeometryType", attribute_or(g, "Type", "XYZ").c_str());
  std::vector<std::size_t> dims;
  if (type == "XYZ" || type == "XY") {
    const std::size_t c = type.size();
    const std::vector<double> v = data(g, dims);
    if (v.size() % c != 0) fail(g, "the point data is not a multiple of " + std::to_string(c));
    for (std::size_t i = 0; i < v.size(); i += c)
      ds.points.push_back({v[i], v[i + 1], c == 3 ? v[i + 2] : 0.0});
    return;
  }
  if (type != "X_Y_Z" && type != "X_Y")
    fail(g, "GeometryType \"" + type + "\" is not read", "write XYZ or XY geometry");
  std::vector<double> axis[3];
  const std::size_t n_axes = type == "X_Y_Z" ? 3 : 2;
  for (std::size_t k = 0; k < n_axes; ++k) axis[k] = data(g, dims, k);
  for (std::size_t k = 1; k < n_axes; ++k)
    if (axis[k].size() != axis[0].size()) fail(g, "the coordinate arrays differ in length");
  for (std::size_t i = 0; i < axis[0].size(); ++i)
    ds.points.push_back({axis[0][i], axis[1][i], n_axes == 3 ? axis[2][i] : 0.0});
}

// XDMF's cell names and Mixed ids, as VTK types (0: skipped; -2: unknown). XDMF's node orders
// are VTK's; solids are kept for a cut (solid_cut.h), the quadratic ones by their corners.
int vtk_type_of(const std::string& name) {
  static const std::pair<const char*, int> kNames[] = {
      {"Triangle", 5},         {"Quadrilateral", 9},  {"Triangle_6", 22},      {"Tri_6", 22},
      {"Quadrilateral_8", 23}, {"Quad_8", 23},        {"Quadrilateral_9", 28}, {"Quad_9", 28},
      {"Polygon", 7},          {"Polyline", 0},       {"Polyvertex", 0},       {"Edge_3", 0},
      {"Tetrahedron", 10},     {"Hexahedron", 12},    {"Wedge", 13},           {"Pyramid", 14},
      {"Tetrahedron_10", 24},  {"Hexahedron_20", 25}, {"Hexahedron_27", 29},   {"Wedge_15", 26},
      {"Pyramid_13", 27}};
  for (const auto& [n, t] : kNames)
    if (name == n) return t;
  return -2;
}

int vtk_type_of_mixed(int id) {
  switch (id) {
    case 1:
    case 2:
    case 0x22:
      return 0;
    case 3:
      return 7;
    case 4:
      return 5;
    case 5:
      return 9;
    case 0x23:
      return 28;
    case 0x24:
      return 22;
    case 0x25:
      return 23;
    case 6:
      return 10;
    case 7:
      return 14;
    case 8:
      return 13;
    case 9:
      return 12;
    case 0x26:
      return 24;
    case 0x27:
      return 27;
    case 0x28:
      return 26;
    case 0x30:
      return 25;
    case 0x32:
      return 29;
    default:
      return -2;
  }
}

void XdmfReader::read_topology(const XmlElement& t, VtkDataset& ds) {
  const std::string type = attribute_or(t, "TopologyType", attribute_or(t, "Type", "").c_str());
  const int vtk = type == "Mixed" ? 0 : vtk_type_of(type);
  if (vtk == -2)
    fail(t, "TopologyType \"" + type + "\" is not read",
         "write triangles, quadrilaterals, polygons or linear and quadratic solids");
  std::vector<std::size_t> dims;
  const std::vector<double> ids = data(t, dims);
  const auto node = [&](double id, std::size_t cell) {
    if (!(id >= 0 && id < static_cast<double>(ds.points.size())))
      throw InputError(file_, at_line(t) + ", cell " + std::to_string(cell),
                       "point id " + std::to_string(id) + " out of range", "the file is corrupt");
    return static_cast<uint32_t>(id);
  };
  const auto add = [&](int cell_type, std::vector<uint32_t>& nodes, std::size_t cell) {
    if (cell_type == 0)
      ++ds.skipped_cells;
    else
      add_vtk_cell(cell_type, nodes, cell, file_, at_line(t) + ", cell " + std::to_string(cell),
                   ds);
  };
  std::vector<uint32_t> nodes;
  std::size_t cell = 0;
  if (type != "Mixed") {
    const std::size_t per =
        dims.size() >= 2
            ? dims.back()
            : std::strtoul(attribute_or(t, "NodesPerElement", "3").c_str(), nullptr, 10);
    if (per == 0 || ids.size() % per != 0) fail(t, "the connectivity is not whole cells");
    for (std::size_t i = 0; i < ids.size(); i += per, ++cell) {
      nodes.clear();
      for (std::size_t k = 0; k < per; ++k) nodes.push_back(node(ids[i + k], cell));
      add(vtk, nodes, cell);
    }
  } else {
    for (std::size_t i = 0; i < ids.size(); ++cell) {
      const int mixed = vtk_type_of_mixed(static_cast<int>(ids[i++]));
      if (mixed == -2) fail(t, "an unknown cell id in the Mixed topology");
      static const std::map<int, std::size_t> kFixed = {
          {5, 3},  {9, 4},  {22, 6},  {23, 8},  {28, 9},  {10, 4},  {12, 8},
          {13, 6}, {14, 5}, {24, 10}, {25, 20}, {26, 15}, {27, 13}, {29, 27}};
      std::size_t per = kFixed.count(mixed) ? kFixed.at(mixed) : 0;
      if (per == 0 && i < ids.size()) per = static_cast<std::size_t>(ids[i++]);  // its count
      if (i + per > ids.size()) fail(t, "the Mixed connectivity ends inside a cell");
      nodes.clear();
      for (std::size_t k = 0; k < per; ++k) nodes.push_back(node(ids[i + k], cell));
      i += per;
      add(mixed, nodes, cell);
    }
  }
  ds.cells = cell;
}

// XDMF's Tensor6 is xx xy xz yy yz zz; VTK's symmetric order (vtk_dataset.h) xx yy zz xy yz xz.
void reorder_tensor6(std::vector<double>& v) {
  for (std::size_t i = 0; i + 5 < v.size(); i += 6) {
    const double xx = v[i], xy = v[i + 1], xz = v[i + 2], yy = v[i + 3], yz = v[i + 4],
                 zz = v[i + 5];
    v[i] = xx, v[i + 1] = yy, v[i + 2] = zz, v[i + 3] = xy, v[i + 4] = yz, v[i + 5] = xz;
  }
}

void XdmfReader::read_attributes(const XmlElement& grid, VtkDataset& ds,
                                 std::vector<std::string>& read) {
  for (const XmlElement* a : grid.children_named("Attribute")) {
    const std::string name = attribute_or(*a, "Name", "unnamed");
    const std::string center = attribute_or(*a, "Center", "Node");
    const std::string type = attribute_or(*a, "AttributeType", "Scalar");
    if (center != "Node" && center != "Cell") continue;  // Grid, Edge, Face: nothing to draw
    auto& arrays = center == "Node" ? ds.point_arrays : ds.cell_arrays;
    if (std::any_of(arrays.begin(), arrays.end(),
                    [&](const VtkArray& x) { return x.name == name; }))
      continue;  // pooled from grids at the same time: the first one's kept
    std::vector<std::size_t> dims;
    VtkArray array{name, 1, data(*a, dims)};
    const std::size_t tuples = center == "Node" ? ds.points.size() : ds.cells;
    if (tuples == 0 || array.values.size() % tuples != 0 || dims.front() != tuples)
      fail(*a, "attribute '" + name + "' has " + std::to_string(dims.front()) + " tuples for " +
                   std::to_string(tuples) + (center == "Node" ? " points" : " cells"));
    array.components = static_cast<int>(array.values.size() / tuples);
    if (type == "Tensor6" && array.components == 6) reorder_tensor6(array.values);
    if (type == "Tensor" || type == "Tensor6") {
      std::string& active = center == "Node" ? ds.active_tensors : ds.active_cell_tensors;
      active = active.empty() ? name : "\x01";  // several: none is "the" tensor
    }
    read.push_back(name + " (" + type + ", " + (center == "Node" ? "points" : "cells") + ")");
    arrays.push_back(std::move(array));
  }
}

// One mesh and the attributes of every grid on it.
VtkDataset XdmfReader::read_part(const std::vector<const XmlElement*>& grids) {
  const XmlElement& first = *grids.front();
  const XmlElement* geometry = part_of(first, "Geometry");
  const XmlElement* topology = part_of(first, "Topology");
  if (!geometry || !topology)
    fail(first, "grid '" + attribute_or(first, "Name", "") + "' has no Topology or Geometry",
         "give each grid a mesh (its own, or by xi:include)");
  VtkDataset ds;
  read_geometry(*geometry, ds);
  read_topology(*topology, ds);
  std::vector<std::string> read;
  for (const XmlElement* g : grids) read_attributes(*g, ds, read);
  for (std::string* active : {&ds.active_tensors, &ds.active_cell_tensors})
    if (*active == "\x01") active->clear();
  std::string list;
  for (const std::string& r : read) list += (list.empty() ? "" : ", ") + r;
  const std::string grid_name = attribute_or(first, "Name", "");
  ds.notes.push_back(
      "XDMF grid " + (grid_name.empty() ? std::string("(unnamed)") : "'" + grid_name + "'") + ": " +
      std::to_string(ds.points.size()) + " points, " + std::to_string(ds.cells) + " cells (" +
      attribute_or(*topology, "TopologyType", "?") + "), attributes " + list);
  return ds;
}

std::string XdmfReader::describe_grids() const {
  std::string s;
  std::vector<TimedGrid> all;
  if (const XmlElement* domain = doc_.root->child("Domain"))
    for (const XmlElement* g : domain->children_named("Grid")) collect(*g, std::nullopt, 0, all);
  for (const TimedGrid& g : all)
    s += (s.empty() ? "" : ", ") + std::string("'") + attribute_or(*g.grid, "Name", "") + "'";
  return s.empty() ? "no grids" : "grids " + s + ", none with an <Attribute>";
}

VtkDataset XdmfReader::read(const std::string& wanted_time) {
  const XmlElement& root = *doc_.root;
  if (root.name != "Xdmf") fail(root, "the root element is not <Xdmf>", "give an XDMF file");
  const XmlElement* domain = root.child("Domain");
  if (!domain) fail(root, "no <Domain>");
  std::vector<TimedGrid> grids;
  for (const XmlElement* g : domain->children_named("Grid")) collect(*g, std::nullopt, 0, grids);
  // A grid with no attribute is a mesh only (dolfinx writes the mesh before the functions).
  std::erase_if(grids, [](const TimedGrid& g) { return g.grid->child("Attribute") == nullptr; });
  if (grids.empty())
    fail(root, "the file holds " + describe_grids(),
         "write the stress into the file too (dolfinx: XDMFFile.write_function)");
  std::vector<double> times;
  for (const TimedGrid& g : grids) times.push_back(g.time.value_or(0.0));
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  const std::size_t chosen = pick_time_step(times, wanted_time, file_);
  // The chosen step's grids, by mesh (the Geometry element they resolve to).
  std::map<const XmlElement*, std::vector<const XmlElement*>> by_mesh;
  std::vector<const XmlElement*> mesh_order;
  for (const TimedGrid& g : grids) {
    if (g.time.value_or(0.0) != times[chosen]) continue;
    const XmlElement* mesh = part_of(*g.grid, "Geometry");
    if (!by_mesh.count(mesh)) mesh_order.push_back(mesh);
    by_mesh[mesh].push_back(g.grid);
  }
  std::vector<VtkDataset> parts;
  for (const XmlElement* mesh : mesh_order) parts.push_back(read_part(by_mesh[mesh]));
  VtkDataset ds =
      parts.size() == 1 ? std::move(parts.front()) : merge_pieces(std::move(parts), file_);
  if (times.size() > 1 || grids.front().time)
    ds.notes.insert(ds.notes.begin(), time_step_note(times, chosen, wanted_time));
  return ds;
}

}  // namespace

VtkDataset read_xdmf(const std::vector<char>& bytes, const std::string& file,
                     const std::string& time) {
  return XdmfReader(bytes, file).read(time);
}

}  // namespace tl
