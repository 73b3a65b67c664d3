// The only translation unit of src/cells/ that sees CGAL.
#include "cells/triangulate.h"

#include "field/geometry2.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <queue>

namespace tl {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// Infos with defined initial values (a plain int would start indeterminate).
struct VertexInfo {
  int index = -1;  // into CellTriangulation::points
};
struct FaceInfo {
  int level = -1;  // nesting level
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using Fb0 = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using Fb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel, Fb0>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: crossing constraints (possible after resampling near a sharp node)
// get an intersection vertex instead of an exception.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Point = Kernel::Point_2;

}  // namespace

CellTriangulation triangulate_cell(const std::vector<std::vector<Vec2>>& loops, double spacing,
                                   const std::vector<Vec2>& extra) {
  CellTriangulation out;
  Cdt cdt;
  for (const auto& loop : loops) {
    std::vector<Cdt::Vertex_handle> vs;
    for (const Vec2& p : loop) {
      Cdt::Vertex_handle v = cdt.insert(Point(p.x, p.y));
      if (v->info().index < 0) {  // a new vertex (a repeated point returns the old one)
        v->info().index = static_cast<int>(out.points.size());
        out.points.push_back(p);
      }
      out.loop_index.push_back(static_cast<uint32_t>(v->info().index));
      vs.push_back(v);
    }
    for (std::size_t i = 0; i < vs.size(); ++i)
      if (vs[i] != vs[(i + 1) % vs.size()]) cdt.insert_constraint(vs[i], vs[(i + 1) % vs.size()]);
  }
  out.boundary_points = out.points.size();

  if (spacing > 0 && !loops.empty() && !loops[0].empty()) {
    const Box2 box = bounding_box(loops[0]);
    const Vec2 lo = box.lo, hi = box.hi;
    const long long i0 = static_cast<long long>(std::ceil(lo.x / spacing)),
                    i1 = static_cast<long long>(std::floor(hi.x / spacing));
    const long long j0 = static_cast<long long>(std::ceil(lo.y / spacing)),
                    j1 = static_cast<long long>(std::floor(hi.y / spacing));
    for (long long j = j0; j <= j1; ++j)
      for (long long i = i0; i <= i1; ++i) {
        const Vec2 p{static_cast<double>(i) * spacing, static_cast<double>(j) * spacing};
        if (!point_in_loops(loops, p)) continue;
        bool clear = true;
        for (const auto& loop : loops) {
          for (std::size_t k = 0; k < loop.size() && clear; ++k)
            clear = distance_to_segment(p, loop[k], loop[(k + 1) % loop.size()]) >= 0.5 * spacing;
          if (!clear) break;
        }
        if (!clear) continue;
        Cdt::Vertex_handle v = cdt.insert(Point(p.x, p.y));
        if (v->info().index < 0) {
          v->info().index = static_cast<int>(out.points.size());
          out.points.push_back(p);
        }
      }
  }
  for (const Vec2& p : extra) {
    Cdt::Vertex_handle v = cdt.insert(Point(p.x, p.y));
    if (v->info().index < 0) {
      v->info().index = static_cast<int>(out.points.size());
      out.points.push_back(p);
    }
  }
  // Vertices CGAL made at crossing constraints.
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (v->info().index >= 0) continue;
    v->info().index = static_cast<int>(out.points.size());
    out.points.push_back({v->point().x(), v->point().y()});
  }

  // A loop whose points are all collinear has no area to triangulate.
  if (cdt.dimension() < 2) return out;

  // Nesting level by breadth-first search from the infinite face: crossing a constraint
  // goes one level deeper. Odd levels are inside the cell.
  std::queue<Cdt::Face_handle> frontier;
  cdt.infinite_face()->info().level = 0;
  frontier.push(cdt.infinite_face());
  std::vector<Cdt::Face_handle> next_level;
  int level = 0;
  while (!frontier.empty()) {
    while (!frontier.empty()) {
      Cdt::Face_handle f = frontier.front();
      frontier.pop();
      for (int k = 0; k < 3; ++k) {
        Cdt::Face_handle g = f->neighbor(k);
        if (g->info().level >= 0) continue;
        if (cdt.is_constrained(Cdt::Edge(f, k))) {
          next_level.push_back(g);
        } else {
          g->info().level = level;
          frontier.push(g);
        }
      }
    }
    ++level;
    for (Cdt::Face_handle g : next_level)
      if (g->info().level < 0) g->info().level = level, frontier.push(g);
    next_level.clear();
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().level % 2 != 1) continue;
    out.triangles.push_back({static_cast<uint32_t>(f->vertex(0)->info().index),
                             static_cast<uint32_t>(f->vertex(1)->info().index),
                             static_cast<uint32_t>(f->vertex(2)->info().index)});
  }
  return out;
}

}  // namespace tl
