#include "sources/vtk_dataset.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "field/mesh_repair.h"
#include "field/mesh_validation.h"
#include "sources/named_components.h"
#include "sources/tensor_components.h"

namespace tl {
namespace {

std::string format_percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %%", 100 * fraction);
  return text;
}

// Chooses the plane frame of the points; throws when they are not planar.
PlaneFrame find_plane(const std::vector<Vec3>& pts, const std::string& file) {
  Vec3 lo{std::numeric_limits<double>::infinity(), 0, 0};
  lo.y = lo.z = lo.x;
  Vec3 hi{-lo.x, -lo.x, -lo.x};
  for (const Vec3& p : pts) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 ext = hi - lo;
  const double extent = std::max({ext.x, ext.y, ext.z});
  const double tol = 1e-6 * extent;
  if (ext.z <= tol) return {{0, 0, 0.5 * (lo.z + hi.z)}, {1, 0, 0}, {0, 1, 0}};
  if (ext.y <= tol) return {{0, 0.5 * (lo.y + hi.y), 0}, {1, 0, 0}, {0, 0, 1}};
  if (ext.x <= tol) return {{0.5 * (lo.x + hi.x), 0, 0}, {0, 1, 0}, {0, 0, 1}};

  // Best-fit plane through the centroid: the normal is the covariance's smallest eigenvector.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Vec3& p : pts) centroid += Eigen::Vector3d(p.x, p.y, p.z);
  centroid /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - centroid;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  const Eigen::Vector3d n = solver.eigenvectors().col(0);
  const Vec3 normal{n.x(), n.y(), n.z()};
  const Vec3 c{centroid.x(), centroid.y(), centroid.z()};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (std::abs(dot(pts[i] - c, normal)) > tol) {
      throw InputError(file, "point " + std::to_string(i),
                       "the points do not lie in one plane (this point is " +
                           std::to_string(dot(pts[i] - c, normal)) + " off the best-fit plane)",
                       "tensorloom renders planar fields: cut the volume by a plane first");
    }
  }
  // e1: the world axis least aligned with the normal, projected into the plane.
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(dot(axes[k], normal)) < std::abs(dot(axes[best], normal))) best = k;
  const Vec3 e1 = normalized(axes[best] - dot(axes[best], normal) * normal);
  const Vec3 e2 = cross(normal, e1);
  return {c, e1, e2};
}

struct PickedArray {
  const VtkArray* array = nullptr;
  bool on_cells = false;  // one tuple per triangle (cell data)
};

bool tensor_sized(const VtkArray& a) {
  return a.components == 3 || a.components == 4 || a.components == 6 || a.components == 9;
}

PickedArray pick_tensor_array(const VtkDataset& ds, const std::string& file,
                              const std::string& wanted) {
  std::string available;
  for (const auto* arrays : {&ds.point_arrays, &ds.cell_arrays})
    for (const VtkArray& a : *arrays)
      available += (available.empty() ? "" : ", ") + a.name + " (" + std::to_string(a.components) +
                   " components, " + (arrays == &ds.cell_arrays ? "cell" : "point") + " data)";
  if (available.empty()) available = "none";
  const auto find = [&](const std::vector<VtkArray>& arrays,
                        const std::string& name) -> const VtkArray* {
    for (const VtkArray& a : arrays)
      if (a.name == name) return &a;
    return nullptr;
  };
  // Point data first: it is what the field is made of; cell data is averaged to the points.
  if (!wanted.empty()) {
    if (const VtkArray* a = find(ds.point_arrays, wanted)) return {a, false};
    if (const VtkArray* a = find(ds.cell_arrays, wanted)) return {a, true};
    throw InputError(file, "point data",
                     "no point or cell array named '" + wanted + "'; found: " + available,
                     "pass --array with one of the names found");
  }
  // 1. The file's own mark: the active tensors (legacy TENSORS, XML Tensors="...").
  if (!ds.active_tensors.empty())
    if (const VtkArray* a = find(ds.point_arrays, ds.active_tensors)) return {a, false};
  if (!ds.active_cell_tensors.empty())
    if (const VtkArray* a = find(ds.cell_arrays, ds.active_cell_tensors)) return {a, true};
  // 2. The one array whose name says stress, with a tensor's component count (point data
  //    before cell data); 3. the one 9-component array that is not a strain.
  const auto only = [&](bool (*accept)(const VtkArray&)) -> std::pair<PickedArray, int> {
    for (const auto* arrays : {&ds.point_arrays, &ds.cell_arrays}) {
      PickedArray found;
      int count = 0;
      for (const VtkArray& a : *arrays)
        if (accept(a)) found = {&a, arrays == &ds.cell_arrays}, ++count;
      if (count > 0) return {found, count};
    }
    return {{}, 0};
  };
  const auto [stress, stress_count] =
      only([](const VtkArray& a) { return tensor_sized(a) && names_stress(a.name); });
  if (stress_count == 1) return stress;
  if (stress_count == 0) {
    const auto [nine, nine_count] =
        only([](const VtkArray& a) { return a.components == 9 && !names_strain(a.name); });
    if (nine_count == 1) return nine;
  }
  throw InputError(file, "point data",
                   stress_count > 1 ? "several arrays are named like stress and none is marked "
                                      "as the active tensors; found: " +
                                          available
                                    : "no tensor array found: no TENSORS attribute, no array "
                                      "named like stress (stress, sigma, S) and no single "
                                      "9-component array; found: " +
                                          available,
                   "pass --array NAME to choose the tensor array");
}

// Cell data to point data. ParaView's "Cell Data to Point Data" takes the mean of the cells
// around each point, which is off by half a cell's gradient everywhere and by more on the
// boundary (there the cells are all on one side). Here each point gets the value at the point
// of a linear least-squares fit to the cells around it (each cell's tensor at its centroid,
// weighted by its area): exact for a linear field, inside and on the boundary alike, and of
// second order for a smooth one. A point with fewer than four cells around it, or whose cells'
// centroids do not span the plane, takes the fit of the nearest point (by rings of neighbours,
// up to three) that has one; where the cells jump (two materials: the fit's residual is large)
// or no point near has a fit, the area-weighted mean is kept. A point of no triangle keeps the
// zero tensor (validation drops unused points).
struct CellMoments {
  double w = 0, x = 0, y = 0, xx = 0, xy = 0, yy = 0;  // Σ area · (1, d, d dᵀ), d = centroid − p
  std::array<double, 3> t{}, tx{}, ty{};               // Σ area · T · (1, d)
  int cells = 0;
};
using LinearFit = std::array<double, 9>;  // (a, gx, gy) for xx, xy, yy: T(d) = a + g·d

// Calls visit(point, area, centroid − point, tensor as xx, xy, yy) for each corner of each cell.
template <class Visit>
void for_each_cell_corner(const TriMesh2& mesh, const std::vector<SymTensor2>& per_triangle,
                          Visit visit) {
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto& tri = mesh.triangles[k];
    const Vec2 a = mesh.points[tri[0]], b = mesh.points[tri[1]], c = mesh.points[tri[2]];
    const double area = 0.5 * std::abs(cross(b - a, c - a));
    const Vec2 centroid = (1.0 / 3.0) * (a + b + c);
    const std::array<double, 3> t = {per_triangle[k].xx, per_triangle[k].xy, per_triangle[k].yy};
    for (uint32_t v : tri) visit(v, area, centroid - mesh.points[v], t);
  }
}

// The fit at point v, or false where its cells are too few or do not span the plane.
bool fit_linear(const CellMoments& q, LinearFit& fit) {
  if (q.cells < 4) return false;  // three cells fit exactly: nothing tells a jump from a slope
  const double mx = q.x / q.w, my = q.y / q.w;
  const double cxx = q.xx / q.w - mx * mx, cxy = q.xy / q.w - mx * my, cyy = q.yy / q.w - my * my;
  const double trace = cxx + cyy, det = cxx * cyy - cxy * cxy;
  const double smallest = 0.5 * trace - std::sqrt(std::max(0.0, 0.25 * trace * trace - det));
  if (!(smallest > 0.05 * trace)) return false;
  const Eigen::Matrix3d normal{{q.w, q.x, q.y}, {q.x, q.xx, q.xy}, {q.y, q.xy, q.yy}};
  const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d x = solver.solve(Eigen::Vector3d(q.t[i], q.tx[i], q.ty[i]));
    fit[3 * i] = x(0), fit[3 * i + 1] = x(1), fit[3 * i + 2] = x(2);
  }
  return true;
}

// For each point without a fit, the nearest point with one (rings of edge neighbours, up to
// three; in a ring the one with the most cells, then the lowest index), or UINT32_MAX.
std::vector<uint32_t> fit_donors(const TriMesh2& mesh, const std::vector<bool>& fitted,
                                 const std::vector<CellMoments>& m) {
  std::vector<uint32_t> donor(mesh.points.size(), UINT32_MAX);
  for (std::size_t v = 0; v < donor.size(); ++v)
    if (fitted[v]) donor[v] = static_cast<uint32_t>(v);
  for (int ring = 0; ring < 3; ++ring) {
    std::vector<uint32_t> next = donor;
    for (const auto& tri : mesh.triangles)
      for (int a = 0; a < 3; ++a)
        for (int b = 1; b < 3; ++b) {
          const uint32_t v = tri[a], d = donor[tri[(a + b) % 3]];
          if (donor[v] != UINT32_MAX || d == UINT32_MAX) continue;
          const uint32_t best = next[v];
          if (best == UINT32_MAX || m[d].cells > m[best].cells ||
              (m[d].cells == m[best].cells && d < best))
            next[v] = d;
        }
    donor.swap(next);
  }
  return donor;
}

std::vector<SymTensor2> cells_to_points(const TriMesh2& mesh,
                                        const std::vector<SymTensor2>& per_triangle) {
  std::vector<CellMoments> m(mesh.points.size());
  for_each_cell_corner(mesh, per_triangle, [&](uint32_t v, double area, Vec2 d, const auto& t) {
    CellMoments& q = m[v];
    q.cells += area > 0;  // a degenerate cell (a cutter's) weighs nothing
    q.w += area, q.x += area * d.x, q.y += area * d.y;
    q.xx += area * d.x * d.x, q.xy += area * d.x * d.y, q.yy += area * d.y * d.y;
    for (int i = 0; i < 3; ++i)
      q.t[i] += area * t[i], q.tx[i] += area * t[i] * d.x, q.ty[i] += area * t[i] * d.y;
  });
  std::vector<LinearFit> fit(mesh.points.size());
  std::vector<bool> fitted(mesh.points.size(), false);
  for (std::size_t v = 0; v < fit.size(); ++v) fitted[v] = fit_linear(m[v], fit[v]);
  // Where the cells jump a linear fit overshoots: a fit whose RMS residual exceeds a tenth of
  // the tensors' spread around the point is not used.
  std::vector<std::array<double, 9>> spread(mesh.points.size());  // residual², lo, hi
  for (auto& s : spread) s = {0, 0, 0, 1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
  for_each_cell_corner(mesh, per_triangle, [&](uint32_t v, double area, Vec2 d, const auto& t) {
    if (!fitted[v]) return;
    for (int i = 0; i < 3; ++i) {
      const double r = t[i] - (fit[v][3 * i] + fit[v][3 * i + 1] * d.x + fit[v][3 * i + 2] * d.y);
      spread[v][i] += area * r * r;
      spread[v][3 + i] = std::min(spread[v][3 + i], t[i]);
      spread[v][6 + i] = std::max(spread[v][6 + i], t[i]);
    }
  });
  // The spread of the tensor (its largest component's), not of each component: a component
  // that is zero up to rounding has residuals as large as its spread.
  for (std::size_t v = 0; v < fit.size(); ++v) {
    double spread_max = 0;
    for (int i = 0; i < 3; ++i)
      spread_max = std::max(spread_max, spread[v][6 + i] - spread[v][3 + i]);
    for (int i = 0; i < 3 && fitted[v]; ++i)
      fitted[v] = std::sqrt(spread[v][i] / m[v].w) <= 0.1 * spread_max;
  }
  const std::vector<uint32_t> donor = fit_donors(mesh, fitted, m);
  std::vector<SymTensor2> out(mesh.points.size());
  for (std::size_t v = 0; v < out.size(); ++v) {
    const CellMoments& q = m[v];
    if (q.w <= 0) continue;
    const uint32_t u = donor[v];
    if (u == UINT32_MAX) {
      out[v] = {q.t[0] / q.w, q.t[1] / q.w, q.t[2] / q.w};
      continue;
    }
    const Vec2 d = mesh.points[v] - mesh.points[u];
    const auto at = [&](int i) {
      return fit[u][3 * i] + fit[u][3 * i + 1] * d.x + fit[u][3 * i + 2] * d.y;
    };
    out[v] = {at(0), at(1), at(2)};
  }
  return out;
}

// `per`: "point" or "cell", what the tuples belong to (for the message).
std::vector<SymTensor2> read_tensors(const VtkArray& a, std::size_t n_points,
                                     const PlaneFrame& frame, const ComponentLayout& layout,
                                     const std::string& file, const char* per) {
  const std::size_t c = static_cast<std::size_t>(a.components);
  if (layout.order.size() != c)
    throw InputError(file, "array '" + a.name + "'",
                     "the array has " + std::to_string(c) + " components, the layout '" +
                         to_string(layout) + "' names " + std::to_string(layout.order.size()),
                     "name one component per value (use _ for values to ignore)");
  if (a.values.size() != n_points * c) {
    throw InputError(file, "array '" + a.name + "'",
                     "expected " + std::to_string(n_points) + " tuples, found " +
                         std::to_string(c ? a.values.size() / c : 0),
                     std::string("give one tensor per ") + per);
  }
  std::vector<SymTensor2> out(n_points);
  for (std::size_t i = 0; i < n_points; ++i)
    out[i] = tensor_from_tuple(a.values.data() + i * c, layout, frame);
  return out;
}

const VtkArray* find_field_array(const VtkDataset& ds, const std::string& name) {
  for (const VtkArray& a : ds.field_arrays)
    if (a.name == name) return &a;
  return nullptr;
}

// The frame a file written by tensorloom keeps (`tensorloom.plane_frame`), if any.
std::optional<PlaneFrame> stored_frame(const VtkDataset& ds) {
  const VtkArray* stored = find_field_array(ds, "tensorloom.plane_frame");
  if (!stored || stored->values.size() != 9) return std::nullopt;
  const auto& v = stored->values;
  return PlaneFrame{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}};
}

// Whether every point lies in the frame's plane (to 1e-9 of the points' extent).
bool lies_in_plane(const std::vector<Vec3>& points, const PlaneFrame& frame) {
  const Vec3 n = cross(frame.e1, frame.e2);
  double extent = 0;
  for (const Vec3& p : points)
    extent = std::max({extent, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  for (const Vec3& p : points)
    if (std::abs(dot(p - frame.origin, n)) > 1e-9 * extent) return false;
  return true;
}

// A cut of a 3-D stress draws its in-plane part Eᵀ·σ·E; how much is left out is the traction
// on the plane, σ·n (its normal and shear parts). Reported as the largest |σ·n| against the
// largest ‖σ‖ (Frobenius) over the field, and where, so a user sees how planar the stress is.
void report_out_of_plane(const VtkArray& a, const ComponentLayout& layout, const PlaneFrame& frame,
                         bool on_cells, TensorField2& field) {
  const Vec3 n = cross(frame.e1, frame.e2);
  const auto c = static_cast<std::size_t>(a.components);
  double largest_traction = 0, largest_norm = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; c > 0 && i < a.values.size() / c; ++i) {
    const std::array<double, 9> m = tuple_as_3x3(a.values.data() + i * c, layout);
    const Vec3 t{m[0] * n.x + m[1] * n.y + m[2] * n.z, m[3] * n.x + m[4] * n.y + m[5] * n.z,
                 m[6] * n.x + m[7] * n.y + m[8] * n.z};
    double norm2 = 0;
    for (double v : m) norm2 += v * v;
    largest_norm = std::max(largest_norm, std::sqrt(norm2));
    if (length(t) > largest_traction) largest_traction = length(t), at = i;
  }
  const double fraction = largest_norm > 0 ? largest_traction / largest_norm : 0;
  char where[96];
  if (on_cells)
    std::snprintf(where, sizeof where, "in cell %zu", at);
  else
    std::snprintf(where, sizeof where, "at (%.4g, %.4g)", field.mesh.points[at].x,
                  field.mesh.points[at].y);
  char text[256];
  std::snprintf(text, sizeof text,
                "out of the plane: the traction on it, |sigma n|, is up to %.3g of the largest "
                "|sigma| (%s); the in-plane part is drawn",
                fraction, where);
  field.notes.push_back(text);
  field.metadata.push_back({"tensorloom.cut_out_of_plane", {fraction}, 1});
}

// What validation changed, for `info` (nothing is changed silently).
void add_repair_notes(const ValidationReport& report, std::vector<std::string>& notes) {
  const MeshRepairs& r = report.repairs;
  if (r.welded_points > 0) {
    std::string note = std::to_string(r.welded_points) + " coincident points welded";
    if (r.welded_tensor_difference > 1e-6)
      note += " (their tensors differ by up to " + format_percent(r.welded_tensor_difference) +
              " of the largest: a discontinuous field; the first point's value kept)";
    notes.push_back(note);
  }
  if (r.dropped_degenerate > 0)
    notes.push_back(std::to_string(r.dropped_degenerate) +
                    " triangles with a zero-length side removed");
  if (r.removed_slivers > 0)
    notes.push_back(std::to_string(r.removed_slivers) + " collinear sliver triangles removed, " +
                    std::to_string(r.split_triangles) +
                    " neighbours split at their middle vertex (the mesh stays conforming)");
  if (report.removed_vertices > 0)
    notes.push_back(std::to_string(report.removed_vertices) + " points no triangle uses removed");
}

}  // namespace

TensorField2 to_tensor_field(VtkDataset ds, const std::string& file, std::string wanted,
                             std::string components) {
  if (ds.points.empty()) throw InputError(file, "", "the file has no points", "");
  if (!ds.solids.empty())
    throw InputError(file, "cell " + std::to_string(ds.solids.front().cell),
                     "a 3-D solid (" + std::to_string(ds.solids.size()) +
                         " volume cells): tensorloom draws planar fields",
                     "cut it by a plane: --cut origin=x,y,z,normal=a,b,c (a scene's "
                     "\"field\": {\"cut\": {\"origin\": […], \"normal\": […]}})");
  // One scalar array per component (Exodus, converted Abaqus results): joined first.
  if (names_component_arrays(components)) {
    wanted = join_named_components(ds, components, file);
    components.clear();
  } else if (wanted.empty()) {
    join_recognised_components(ds);
  }
  TensorField2 field;
  field.origin = file;
  // Our own files keep the cut's frame as field data, their points either in the 2-D
  // coordinates (z = 0) or in the world on that plane (vtu_writer.h).
  const std::optional<PlaneFrame> stored = ds.plane ? std::nullopt : stored_frame(ds);
  const bool world_points = stored && lies_in_plane(ds.points, *stored);
  const PlaneFrame frame = ds.plane       ? *ds.plane
                           : world_points ? *stored
                                          : find_plane(ds.points, file);
  field.mesh.points.resize(ds.points.size());
  for (std::size_t i = 0; i < ds.points.size(); ++i) {
    const Vec3 d = ds.points[i] - frame.origin;
    field.mesh.points[i] = {dot(d, frame.e1), dot(d, frame.e2)};
  }
  field.mesh.triangles = std::move(ds.triangles);
  field.notes = ds.notes;
  field.unit = ds.unit;
  if (ds.skipped_cells > 0)
    field.notes.push_back(std::to_string(ds.skipped_cells) +
                          " vertex and line cells skipped (only faces are read)");
  const PickedArray picked = pick_tensor_array(ds, file, wanted);
  std::string layout_note;
  const ComponentLayout layout =
      components.empty() ? checked_component_layout(picked.array->components, picked.array->values,
                                                    file, picked.array->name, layout_note)
                         : parse_component_layout(components, file, "components");
  // Say what was assumed where it is not the obvious reading (3, 6 or 9 components).
  if (!layout_note.empty()) {
    field.notes.push_back(layout_note);
  } else if (!components.empty() || picked.array->components == 4) {
    bool has_zz = false;
    for (Component k : layout.order) has_zz |= k == Component::kZZ;
    field.notes.push_back("components of '" + picked.array->name + "': " + to_string(layout) +
                          (layout.world_axes ? " (world axes, projected into the plane)"
                           : has_zz          ? " (in the plane; zz, out of it, ignored)"
                                             : " (in the plane)"));
  }
  if (picked.on_cells) {
    // One tensor per cell of the file, given to each triangle the cell was split into.
    const std::size_t cells = ds.triangle_cell.empty() ? field.mesh.triangles.size() : ds.cells;
    const std::vector<SymTensor2> per_cell =
        read_tensors(*picked.array, cells, frame, layout, file, "cell");
    std::vector<SymTensor2> per_triangle(field.mesh.triangles.size());
    for (std::size_t t = 0; t < per_triangle.size(); ++t)
      per_triangle[t] = per_cell[ds.triangle_cell.empty() ? t : ds.triangle_cell[t]];
    // Fitted on the welded mesh: points written once per cell or per piece are one node, and
    // the cells around it are all of its cells.
    const std::vector<uint32_t> same = coincident_points(field.mesh);
    TriMesh2 welded = field.mesh;
    for (auto& t : welded.triangles)
      for (uint32_t& v : t) v = same[v];
    field.tensors = cells_to_points(welded, per_triangle);
    for (std::size_t v = 0; v < same.size(); ++v) field.tensors[v] = field.tensors[same[v]];
    field.notes.push_back("tensors from the cell array '" + picked.array->name +
                          "', fitted at the points (linear least squares over the cells around "
                          "each)");
  } else {
    field.tensors = read_tensors(*picked.array, ds.points.size(), frame, layout, file, "point");
  }
  if (ds.plane && layout.world_axes)
    report_out_of_plane(*picked.array, layout, frame, picked.on_cells, field);
  field.frame = frame;
  if (stored && !world_points && frame.origin.z == 0 && frame.e1.x == 1 && frame.e2.y == 1)
    field.frame = *stored;
  for (VtkArray& a : ds.field_arrays)
    field.metadata.push_back({a.name, std::move(a.values), a.components});
  add_repair_notes(validate_and_repair(field, file), field.notes);
  return field;
}

std::string vtk_cell_type_name(int type) {
  static const char* names[] = {
      "VTK_EMPTY_CELL", "VTK_VERTEX",         "VTK_POLY_VERTEX", "VTK_LINE",  "VTK_POLY_LINE",
      "VTK_TRIANGLE",   "VTK_TRIANGLE_STRIP", "VTK_POLYGON",     "VTK_PIXEL", "VTK_QUAD",
      "VTK_TETRA",      "VTK_VOXEL",          "VTK_HEXAHEDRON",  "VTK_WEDGE", "VTK_PYRAMID"};
  static const std::pair<int, const char*> higher[] = {
      {21, "VTK_QUADRATIC_EDGE"},         {22, "VTK_QUADRATIC_TRIANGLE"},
      {23, "VTK_QUADRATIC_QUAD"},         {24, "VTK_QUADRATIC_TETRA"},
      {25, "VTK_QUADRATIC_HEXAHEDRON"},   {28, "VTK_BIQUADRATIC_QUAD"},
      {68, "VTK_LAGRANGE_CURVE"},         {69, "VTK_LAGRANGE_TRIANGLE"},
      {70, "VTK_LAGRANGE_QUADRILATERAL"}, {71, "VTK_LAGRANGE_TETRAHEDRON"},
      {72, "VTK_LAGRANGE_HEXAHEDRON"},    {75, "VTK_BEZIER_TRIANGLE"},
      {76, "VTK_BEZIER_QUADRILATERAL"},   {78, "VTK_BEZIER_TETRAHEDRON"},
      {79, "VTK_BEZIER_HEXAHEDRON"}};
  std::string n = type >= 0 && type < 15 ? names[type] : "cell type";
  for (const auto& [id, name] : higher)
    if (id == type) n = name;
  return n + " (" + std::to_string(type) + ")";
}

}  // namespace tl
