// printers.h — how GoogleTest prints tensorloom's structs when an expectation on them fails,
// instead of their raw bytes. Every test binary includes it (tensorloom_test() in
// tests/CMakeLists.txt passes -include), so a comparison of these types anywhere prints them.
// Small structs print their values; the large results (a segmentation, cell geometry, a stripe
// phase) print a summary of sizes that says where to look, and their own tests compare parts.
#pragma once

#include <ostream>

#include "cells/cell_geometry.h"
#include "field/eigen2.h"
#include "field/tensor2.h"
#include "field/vec.h"
#include "phase/stripe_phase.h"
#include "render/film.h"
#include "segmentation/segmentation.h"
#include "topology/degenerate_points.h"

namespace tl {

inline void PrintTo(const Vec2& v, std::ostream* os) {
  *os << "(" << v.x << ", " << v.y << ")";
}
inline void PrintTo(const Vec3& v, std::ostream* os) {
  *os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
inline void PrintTo(const SymTensor2& t, std::ostream* os) {
  *os << "{xx " << t.xx << ", xy " << t.xy << ", yy " << t.yy << "}";
}
inline void PrintTo(const Eigen2& e, std::ostream* os) {
  *os << "{λ1 " << e.lambda1 << ", λ2 " << e.lambda2 << ", major ";
  PrintTo(e.major, os);
  *os << (e.isotropic ? ", isotropic}" : "}");
}
inline void PrintTo(const PixelRect& r, std::ostream* os) {
  *os << "[" << r.x0 << "," << r.y0 << "," << r.x1 << "," << r.y1 << ")";
}
inline void PrintTo(const DegeneratePoint& p, std::ostream* os) {
  *os << "{degenerate point at ";
  PrintTo(p.position, os);
  *os << ", index2 " << p.index2 << ", " << p.rays.size() << " rays, radius " << p.radius << "}";
}
inline void PrintTo(const Cell& c, std::ostream* os) {
  *os << "{cell " << c.id << ", class " << static_cast<int>(c.cls) << ", area " << c.area << ", "
      << c.sides.size() << " sides, " << c.holes.size() << " holes}";
}
inline void PrintTo(const Segmentation& s, std::ostream* os) {
  *os << "{segmentation: " << s.degenerate.points.size() << " degenerate points, " << s.lines.size()
      << " lines, " << s.chains.size() << " chains, " << s.cells.size() << " cells}";
}
inline void PrintTo(const CellMesh& m, std::ostream* os) {
  *os << "{cell mesh " << m.cell << ": " << m.points.size() << " points, " << m.triangles.size()
      << " triangles, parameterization " << static_cast<int>(m.parameterization)
      << ", barycentroid ";
  PrintTo(m.barycentroid, os);
  *os << "}";
}
inline void PrintTo(const CellGeometry& g, std::ostream* os) {
  *os << "{cell geometry: " << g.cells.size() << " cells, " << g.stats.vertices << " vertices, "
      << g.stats.triangles << " triangles}";
}
inline void PrintTo(const StripePhase& p, std::ostream* os) {
  *os << "{stripe phase of the " << (p.field == EigenField::kMajor ? "major" : "minor")
      << " field: ν " << p.frequency << ", " << p.corner_phase.size() << " triangles, "
      << p.branches.size() << " branch triangles, eigenvalue " << p.eigenvalue << "}";
}

}  // namespace tl
