// subdivided_mesh.h — the mesh a stripe phase is solved on when the field's own triangles are
// too large for its period: every field triangle cut into k² triangles of one k-th of its
// sides (k segments per edge), the tensors interpolated linearly as the field itself is.
//
// The phase must turn by well under π per edge to be solved without aliasing (four edges a
// period, stripe_phase.h), and it is linear on each triangle it is solved on, so a data mesh
// coarser than a quarter of the stripe period gives kinked stripes and forks that gather many
// stripes (issue 33). Refining only the phase mesh keeps the data as it was read and lets the
// phase follow the eigenvectors' curvature inside each field triangle.
//
// The refinement is regular, so a point of a field triangle finds its sub-triangle from its
// barycentric coordinates alone (locate_sub_triangle) and no refined mesh is kept for sampling.
// In field triangle T with corners P0, P1, P2, the lattice point (i, j), i + j ≤ k, lies at
// P0 + (i/k)(P1 − P0) + (j/k)(P2 − P0). Its sub-triangles, numbered T·k² + local:
//   "up"   (i, j), (i+1, j), (i, j+1)        for i + j ≤ k − 1: local j·k − j(j−1)/2 + i
//   "down" (i+1, j), (i+1, j+1), (i, j+1)    for i + j ≤ k − 2: local k(k+1)/2 + j(k−1) −
//                                                                     j(j−1)/2 + i
// both counter-clockwise when T is. Vertices: the field's first (same numbers), then k − 1 per
// field edge, then (k − 1)(k − 2)/2 inside each field triangle.
//
//   k = 2: a triangle becomes four (three "up" at its corners, one "down" in the middle).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "field/tensor_field.h"

namespace tl {

constexpr int kMaxSubdivision = 64;

struct SubdividedField {
  TensorField2 field;          // mesh and tensors (metadata and notes left empty)
  std::vector<double> values;  // the per-vertex values given, interpolated alike
};

// `values` empty or one per field vertex. 1 ≤ k ≤ kMaxSubdivision (1: the field's own mesh).
SubdividedField subdivide_field(const TensorField2& field, int k,
                                const std::vector<double>& values = {});

// The vertex count subdivide_field(field, k) gives, without building it.
std::size_t subdivided_vertex_count(const TriMesh2& mesh, int k);

struct SubTriangle {
  uint32_t local = 0;                          // 0 .. k² − 1, numbered as in the header
  std::array<double, 3> bary{};                // in the sub-triangle
  std::array<std::array<int, 2>, 3> corner{};  // its corners' lattice points (i, j)
};

// The sub-triangle of a field triangle that holds barycentric coordinates `bary` (a point on a
// side between two sub-triangles goes to either; coordinates a rounding outside go to the
// nearest sub-triangle, clamped).
// Inline: it is part of every phase sample of a render.
inline SubTriangle locate_sub_triangle(int k, const std::array<double, 3>& bary) {
  const double u = std::clamp(k * bary[1], 0.0, static_cast<double>(k));
  const double v = std::clamp(k * bary[2], 0.0, static_cast<double>(k));
  int j = std::min(static_cast<int>(v), k - 1);
  int i = std::min(static_cast<int>(u), k - 1 - j);
  const double fu = u - i, fv = v - j;
  // The weights as three scalars until the end: kept in an array through the clamping loops
  // they went through memory and back as a wider load, a stall in every phase sample.
  SubTriangle s;
  double b0, b1, b2;
  if (fu + fv <= 1 || i + j == k - 1) {
    s.local = static_cast<uint32_t>(j * k - j * (j - 1) / 2 + i);
    b0 = 1 - fu - fv, b1 = fu, b2 = fv;
    s.corner = {{{i, j}, {i + 1, j}, {i, j + 1}}};
  } else {
    s.local = static_cast<uint32_t>(k * (k + 1) / 2 + j * (k - 1) - j * (j - 1) / 2 + i);
    b0 = 1 - fv, b1 = fu + fv - 1, b2 = 1 - fu;
    s.corner = {{{i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
  }
  // A point a rounding outside its triangle: the nearest point of the sub-triangle.
  b0 = std::max(b0, 0.0), b1 = std::max(b1, 0.0), b2 = std::max(b2, 0.0);
  const double sum = b0 + b1 + b2;
  if (sum != 1)  // as a rule it is 1, and x / 1 is x: the division only where it changes a bit
    b0 /= sum, b1 /= sum, b2 /= sum;
  s.bary = {b0, b1, b2};
  return s;
}

}  // namespace tl
