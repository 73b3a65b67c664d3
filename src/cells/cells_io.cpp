#include "cells/cells_io.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/binary_io.h"
#include "core/checked_file.h"
#include "field/invariants.h"
#include "sources/vtu_builder.h"

namespace tl {
namespace {

constexpr char kMagic[] = "TLCELv2\n";  // v2: XXH3 checksums
// Raised with every change of the cell stage that changes a result (segmentation/cache.cpp's
// kSegmentationResults for the cells; 2: issue 33, quad cells with a point stored once for two;
// 3: barycentroids by Newton's method from four starts, the fallback (s, t) with them).
constexpr uint32_t kCellResults = 3;

}  // namespace

std::string cell_geometry_cache_key(const std::string& segmentation_key, const CellParams& p) {
  uint64_t h = fnv1a(kMagic, sizeof(kMagic));
  h = fnv1a(&kCellResults, sizeof kCellResults, h);
  h = fnv1a(segmentation_key.data(), segmentation_key.size(), h);
  const double values[] = {p.resample.d_min, p.resample.d_max, p.resample.max_angle_degrees,
                           p.steiner_spacing, p.corner_angle_degrees};
  h = fnv1a(values, sizeof(values), h);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string encode_cell_geometry(const CellGeometry& g) {
  BinaryWriter w;
  w.pod<uint64_t>(g.chains.size());
  for (const auto& c : g.chains) w.pods(c);
  w.pod<uint64_t>(g.cells.size());
  for (const CellMesh& m : g.cells) {
    w.pod(m.cell), w.pod(m.cls), w.pod(m.parameterization);
    w.pods(m.points), w.pods(m.st), w.pods(m.tensors), w.pods(m.triangles);
    w.pod<uint64_t>(m.outer_points), w.pod<uint64_t>(m.boundary_points);
    w.pod(m.barycentroid), w.pod(m.barycentroid_tensor), w.pod(m.frame), w.pod(m.area),
        w.pod(m.flipped);
  }
  w.pod(g.stats);
  return w.bytes;
}

void save_cell_geometry(const CellGeometry& g, const std::string& path, const std::string& key) {
  write_checked_file(path, kMagic, key, encode_cell_geometry(g));
}

std::optional<CellGeometry> load_cell_geometry(const std::string& path, const std::string& key,
                                               std::string& why) {
  const std::optional<std::string> payload = read_checked_file(path, kMagic, key, why);
  if (!payload) return std::nullopt;
  return decode_cell_geometry(*payload, why);
}

std::optional<CellGeometry> decode_cell_geometry(const std::string& payload, std::string& why) {
  try {
    BinaryReader r(payload.data(), payload.size());
    CellGeometry g;
    const uint64_t chains = r.pod<uint64_t>();
    for (uint64_t i = 0; i < chains; ++i) g.chains.push_back(r.pods<Vec2>());
    const uint64_t cells = r.pod<uint64_t>();
    for (uint64_t i = 0; i < cells; ++i) {
      CellMesh m;
      m.cell = r.pod<uint32_t>(), m.cls = r.enumerator(CellClass::kOther),
      m.parameterization = r.enumerator(Parameterization::kNone);
      m.points = r.pods<Vec2>(), m.st = r.pods<Vec2>(), m.tensors = r.pods<SymTensor2>();
      m.triangles = r.pods<std::array<uint32_t, 3>>();
      m.outer_points = r.pod<uint64_t>(), m.boundary_points = r.pod<uint64_t>();
      m.barycentroid = r.pod<Vec2>(), m.barycentroid_tensor = r.pod<SymTensor2>(),
      m.frame = r.pod<Eigen2>();
      m.area = r.pod<double>(), m.flipped = r.pod<int>();
      // The invariants cell_geometry.h states for every state the builder produces.
      const auto bad = [&](const std::string& what) {
        throw std::runtime_error("inconsistent cell " + std::to_string(i) + ": " + what);
      };
      if (m.st.size() != m.points.size() || m.tensors.size() != m.points.size())
        bad("(s, t) or tensors not one per point");
      if (m.outer_points > m.boundary_points || m.boundary_points > m.points.size())
        bad("loop point counts out of order");
      if (m.parameterization == Parameterization::kNone &&
          !(m.points.empty() && m.triangles.empty()))
        bad("an untriangulated cell with geometry");
      for (const auto& t : m.triangles)
        for (uint32_t v : t)
          if (v >= m.points.size()) throw std::runtime_error("bad vertex index");
      g.cells.push_back(std::move(m));
    }
    g.stats = r.pod<CellGeometryStats>();
    if (!r.done()) throw std::runtime_error("trailing bytes");
    return g;
  } catch (const std::exception& e) {
    why = std::string("unreadable: ") + e.what();
    return std::nullopt;
  }
}

void write_cells_vtu(const CellGeometry& g, const std::string& path, double A) {
  VtuBuilder b;
  std::vector<double> st, tensor, l1, l2, tau, taur, cell, cls, kind, cell_of_cell;
  for (const CellMesh& m : g.cells) {
    const int64_t base = static_cast<int64_t>(b.points.size() / 3);
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      const Eigen2 e = eigen_decompose(m.tensors[i]);
      const Invariants inv = compute_invariants(e, A);
      const SymTensor2& t = m.tensors[i];
      b.points.insert(b.points.end(), {m.points[i].x, m.points[i].y, 0.0});
      st.insert(st.end(), {m.st[i].x, m.st[i].y});
      tensor.insert(tensor.end(), {t.xx, t.xy, 0, t.xy, t.yy, 0, 0, 0, 0});
      l1.push_back(e.lambda1), l2.push_back(e.lambda2), tau.push_back(inv.tau),
          taur.push_back(inv.tau_r);
      cell.push_back(m.cell), cls.push_back(static_cast<double>(m.cls));
    }
    for (const auto& t : m.triangles) {
      b.add_cell(VtuBuilder::kTriangle, {base + t[0], base + t[1], base + t[2]});
      kind.push_back(0), cell_of_cell.push_back(m.cell);
    }
  }
  // Barycentroids as vertices, with their own point data.
  for (const CellMesh& m : g.cells) {
    if (m.triangles.empty()) continue;
    const int64_t id = static_cast<int64_t>(b.points.size() / 3);
    const Eigen2 e = m.frame;
    const SymTensor2& t = m.barycentroid_tensor;
    b.points.insert(b.points.end(), {m.barycentroid.x, m.barycentroid.y, 0.0});
    st.insert(st.end(), {0.5, 0.5});
    tensor.insert(tensor.end(), {t.xx, t.xy, 0, t.xy, t.yy, 0, 0, 0, 0});
    const Invariants inv = compute_invariants(e, A);
    l1.push_back(e.lambda1), l2.push_back(e.lambda2), tau.push_back(inv.tau),
        taur.push_back(inv.tau_r);
    cell.push_back(m.cell), cls.push_back(static_cast<double>(m.cls));
    b.add_cell(VtuBuilder::kVertex, {id});
    kind.push_back(1), cell_of_cell.push_back(m.cell);
  }
  b.point_array("st", 2, st);
  b.point_array("tensor", 9, tensor);
  b.point_array("lambda1", 1, l1);
  b.point_array("lambda2", 1, l2);
  b.point_array("tau", 1, tau);
  b.point_array("tauR", 1, taur);
  b.point_array("cell", 1, cell);
  b.point_array("class", 1, cls);
  b.cell_array("kind", 1, kind);
  b.cell_array("cell", 1, cell_of_cell);
  b.active_tensors = "tensor";
  b.active_scalars = "tauR";
  b.write(path, "tensorloom cell geometry");
}

void add_cells_to_report(nlohmann::json& report, const CellGeometry& g) {
  auto& cells = report["cells"];
  for (std::size_t i = 0; i < g.cells.size() && i < cells.size(); ++i) {
    const CellMesh& m = g.cells[i];
    cells[i]["barycentroid"] = {{"x", m.barycentroid.x}, {"y", m.barycentroid.y}};
    cells[i]["parameterization"] = to_string(m.parameterization);
    cells[i]["triangles"] = m.triangles.size();
  }
  report["cell_geometry"] = {{"seconds", g.stats.seconds},
                             {"vertices", g.stats.vertices},
                             {"triangles", g.stats.triangles},
                             {"quad", g.stats.quad},
                             {"fallback", g.stats.fallback},
                             {"none", g.stats.none},
                             {"kept_by_angle", g.stats.kept_by_angle},
                             {"d_min", g.stats.d_min},
                             {"d_max", g.stats.d_max}};
}

}  // namespace tl
