// Files written by the real writers (tests/data/writers/: FEniCSx's VTKFile and XDMFFile,
// FreeFEM's savevtk, VTK's cutter, meshio's XDMF and Exodus — each made by the script beside
// it), read with no option, against the closed form of the problem each solves. The
// tolerance of each says what it allows.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "core/error.h"
#include "field/eigen2.h"
#include "sources/cube_load.h"
#include "sources/plane_cut.h"
#include "sources/read_field.h"

namespace tl {
namespace {

std::string writers(const std::string& name) {
  return std::string(TL_TEST_DATA) + "/writers/" + name;
}

bool has_note(const TensorField2& f, const std::string& text) {
  for (const std::string& n : f.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

std::string notes(const TensorField2& f) {
  std::string s;
  for (const std::string& n : f.notes) s += n + "\n";
  return s;
}

// The end-loaded cantilever of dolfinx_cantilever.py: L = 4, c = 0.5, load P at x = 0.
SymTensor2 cantilever(Vec2 p, double load) {
  const double c = 0.5, inertia = 2 * c * c * c / 3;
  return {-load * p.x * p.y / inertia, -load * (c * c - p.y * p.y) / (2 * inertia), 0.0};
}

// The Lamé cylinder (1 ≤ r ≤ 2, internal pressure p, outer wall free).
SymTensor2 lame(Vec2 p, double pressure) {
  const double r2 = p.x * p.x + p.y * p.y, r = std::sqrt(r2);
  const double srr = pressure / 3 * (1 - 4 / r2), stt = pressure / 3 * (1 + 4 / r2);
  const double c = p.x / r, s = p.y / r;
  return {srr * c * c + stt * s * s, (srr - stt) * s * c, srr * s * s + stt * c * c};
}

double difference(const SymTensor2& a, const SymTensor2& b) {
  return std::max({std::abs(a.xx - b.xx), std::abs(a.xy - b.xy), std::abs(a.yy - b.yy)});
}

// The largest |T − closed form| at the vertices `inside` accepts, over the largest |closed form|.
template <class Exact, class Inside>
double worst_relative_error(const TensorField2& f, Exact exact, Inside inside) {
  double worst = 0, largest = 0;
  for (std::size_t i = 0; i < f.mesh.points.size(); ++i) {
    const SymTensor2 e = exact(f.mesh.points[i]);
    largest = std::max({largest, std::abs(e.xx), std::abs(e.xy), std::abs(e.yy)});
    if (inside(f.mesh.points[i])) worst = std::max(worst, difference(f.tensors[i], e));
  }
  return worst / largest;
}

// The slice's area and principal-stress ranges against VTK's own (vtk_cut_slice.expected.json),
// within 1e-4.
void expect_vtks_measures(const TensorField2& f, const nlohmann::json& expected) {
  double area = 0, l1[2] = {1e300, -1e300}, l2[2] = {1e300, -1e300};
  for (const auto& t : f.mesh.triangles)
    area += 0.5 * std::abs(cross(f.mesh.points[t[1]] - f.mesh.points[t[0]],
                                 f.mesh.points[t[2]] - f.mesh.points[t[0]]));
  for (const SymTensor2& t : f.tensors) {
    const Eigen2 e = eigen_decompose(t);
    l1[0] = std::min(l1[0], e.lambda1), l1[1] = std::max(l1[1], e.lambda1);
    l2[0] = std::min(l2[0], e.lambda2), l2[1] = std::max(l2[1], e.lambda2);
  }
  EXPECT_NEAR(area, expected["area"].get<double>(), 1e-4 * expected["area"].get<double>());
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(l1[k], expected["lambda1"][k].get<double>(), 1e-4);
    EXPECT_NEAR(l2[k], expected["lambda2"][k].get<double>(), 1e-4);
  }
}

const auto everywhere = [](Vec2) { return true; };

TEST(WriterFixtures, DolfinxVtkFileCollectionReadsTheLastStepExactly) {
  // .pvd → .pvtu → .vtu of VTK_LAGRANGE_TRIANGLE cells with dolfinx's 9-value padded 2×2. P3
  // displacements hold the cubic closed form, so the P1 stress is exact at the nodes up to
  // the solver's rounding.
  const TensorField2 f = read_tensor_field(writers("dolfinx_p1.pvd"));
  EXPECT_EQ(f.mesh.points.size(), 297u);
  EXPECT_EQ(f.mesh.triangles.size(), 512u);
  EXPECT_LT(worst_relative_error(
                f, [](Vec2 p) { return cantilever(p, 1.0); }, everywhere),
            1e-9);
  EXPECT_TRUE(has_note(f, "2 time steps (0, 1): read t = 1 (the last")) << notes(f);
  EXPECT_TRUE(has_note(f, "padded with five zeros")) << notes(f);
  // The first step, by value and by name, has half the load.
  for (const char* first : {"0", "first"}) {
    ReadOptions o;
    o.time = first;
    const TensorField2 f0 = read_tensor_field(writers("dolfinx_p1.pvd"), o);
    EXPECT_LT(worst_relative_error(
                  f0, [](Vec2 p) { return cantilever(p, 0.5); }, everywhere),
              1e-9);
  }
  ReadOptions missing;
  missing.time = "0.5";
  try {
    read_tensor_field(writers("dolfinx_p1.pvd"), missing);
    ADD_FAILURE() << "no step at 0.5 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.fix().find("the steps: 0, 1"), std::string::npos) << e.what();
  }
}

TEST(WriterFixtures, DolfinxPieceReadsAloneAndAThreeByThreeReadingWouldBeWrong) {
  const TensorField2 f = read_tensor_field(writers("dolfinx_p1_p0_000001.vtu"));
  EXPECT_LT(worst_relative_error(
                f, [](Vec2 p) { return cantilever(p, 1.0); }, everywhere),
            1e-9);
  // What the old 9-value rule read: the 3×3 row-major, its symmetric part. yy lands in σyx,
  // so the shear is averaged with σyy (here 0): at the free end, in pure shear, the principal
  // stresses come out half their size — the "off by 48–84 %".
  ReadOptions as_3x3;
  as_3x3.components = "xx,xy,xz,yx,yy,yz,zx,zy,zz";
  const TensorField2 wrong = read_tensor_field(writers("dolfinx_p1_p0_000001.vtu"), as_3x3);
  double worst = 0;
  for (std::size_t i = 0; i < wrong.mesh.points.size(); ++i) {
    const Eigen2 e = eigen_decompose(cantilever(wrong.mesh.points[i], 1.0));
    const double size = std::max(std::abs(e.lambda1), std::abs(e.lambda2));
    if (size > 1e-6)
      worst =
          std::max(worst, std::abs(eigen_decompose(wrong.tensors[i]).lambda1 - e.lambda1) / size);
  }
  EXPECT_GT(worst, 0.48);
}

TEST(WriterFixtures, DolfinxXdmfPointAndCellStress) {
  const TensorField2 p1 = read_tensor_field(writers("dolfinx_p1.xdmf"));
  EXPECT_LT(worst_relative_error(
                p1, [](Vec2 p) { return cantilever(p, 1.0); }, everywhere),
            1e-9);
  EXPECT_TRUE(has_note(p1, "attributes stress (Tensor, points)")) << notes(p1);
  // DG0: the exact stress at each cell's midpoint (σxx bilinear, σxy quadratic), fitted at the
  // points by linear least squares: exact for the linear part, O(h²) off for the rest — 0.69 %
  // of the largest stress inside, 0.87 % on the boundary, where a point's own cells are all on
  // one side and it takes its neighbour's fit (their mean, ParaView's Cell Data to Point Data,
  // is 14 % off at the clamped corner).
  const TensorField2 dg0 = read_tensor_field(writers("dolfinx_dg0.xdmf"));
  EXPECT_TRUE(has_note(dg0, "attributes stress (Tensor, cells)")) << notes(dg0);
  EXPECT_TRUE(has_note(dg0, "fitted at the points")) << notes(dg0);
  const auto inner = [](Vec2 p) { return p.x > 0.01 && p.x < 3.99 && std::abs(p.y) < 0.49; };
  const auto exact = [](Vec2 p) { return cantilever(p, 1.0); };
  EXPECT_LT(worst_relative_error(dg0, exact, inner), 0.0075);
  EXPECT_LT(worst_relative_error(dg0, exact, everywhere), 0.01);
}

TEST(WriterFixtures, FreefemSavevtkWithBlanksInItsCounts) {
  // NumberOfCells=" 2842": VTK reads it; so do we. P2 displacements, the stress projected to
  // P1 by FreeFEM: its error at the nodes is the FEM's own, 0.56 % on the inner wall (where the
  // stress gradient is steepest) and 0.41 % at most inside (measured with VTK's own reader).
  const TensorField2 f = read_tensor_field(writers("freefem_lame.vtu"));
  EXPECT_EQ(f.mesh.points.size(), 1421u);
  EXPECT_TRUE(has_note(f, "216 vertex and line cells skipped")) << notes(f);
  const auto inside = [](Vec2 p) {
    const double r = std::hypot(p.x, p.y);
    return r > 1.05 && r < 1.95;
  };
  EXPECT_LT(worst_relative_error(
                f, [](Vec2 p) { return lame(p, 1.0); }, inside),
            0.005);
}

TEST(WriterFixtures, VtkCutterSliceReadsWithItsRepairsReported) {
  // The cutter gives every triangle its own points and a degenerate triangle wherever the
  // plane passes through a vertex; VTK's own measures of the slice are in the .json beside it.
  const TensorField2 f = read_tensor_field(writers("vtk_cut_slice.vtp"));
  std::ifstream in(writers("vtk_cut_slice.expected.json"));
  const nlohmann::json expected = nlohmann::json::parse(in);
  const std::size_t points = expected["points"], degenerate = expected["degenerate"];
  EXPECT_TRUE(
      has_note(f, std::to_string(points - f.mesh.points.size()) + " coincident points welded"))
      << notes(f);
  EXPECT_TRUE(has_note(f, std::to_string(degenerate) + " triangles with a zero-length side"))
      << notes(f);
  expect_vtks_measures(f, expected);
  // The closed form (vtk_cut_slice.py) at every vertex, put back in 3-D by the field's frame
  // and projected into the plane: exact, as the cutter interpolates a linear field, up to the
  // float32 points of vtkImageData (3.4e-8 of the largest stress).
  const auto exact = [&](Vec2 q) {
    const Vec3 x = f.frame.origin + q.x * f.frame.e1 + q.y * f.frame.e2;
    const double s[3][3] = {{3 * x.y - 2 * x.z + 1, 0.5, -0.25}, {0.5, 0, 0}, {-0.25, 0, 0}};
    const Vec3 e[2] = {f.frame.e1, f.frame.e2};
    double r[2][2] = {};
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            const double ei[3] = {e[a].x, e[a].y, e[a].z}, ej[3] = {e[b].x, e[b].y, e[b].z};
            r[a][b] += ei[i] * s[i][j] * ej[j];
          }
    return SymTensor2{r[0][0], r[0][1], r[1][1]};
  };
  EXPECT_LT(worst_relative_error(f, exact, everywhere), 1e-6);
}

TEST(WriterFixtures, OurCutOfTheSolidIsVtksCutWithoutItsRepairs) {
  // The solid the cutter cut (vtk_cut_solid.vtu, VTK's tetrahedra), cut by tensorloom on the
  // same plane: the same area and principal-stress ranges as VTK's slice, within 1e-4, with no
  // point to weld and no degenerate triangle to drop.
  std::ifstream in(writers("vtk_cut_slice.expected.json"));
  const nlohmann::json expected = nlohmann::json::parse(in);
  ReadOptions o;
  o.cut = SolidCut{{1, 0.5, 0.5}, {1, 2, 3}};
  const TensorField2 f = read_tensor_field(writers("vtk_cut_solid.vtu"), o);
  expect_vtks_measures(f, expected);
  for (const std::string& n : f.notes) {
    EXPECT_EQ(n.find("welded"), std::string::npos) << n;
    EXPECT_EQ(n.find("removed"), std::string::npos) << n;
  }
  // Without a cut the solid is refused, saying how to cut it.
  try {
    read_tensor_field(writers("vtk_cut_solid.vtu"));
    ADD_FAILURE() << "a solid was read without a cut";
  } catch (const InputError& e) {
    EXPECT_NE(e.fix().find("--cut origin=x,y,z,normal=a,b,c"), std::string::npos) << e.what();
  }
}

TEST(WriterFixtures, DolfinxSolidCutIsTheBuiltInTwoPointLoad) {
  // dolfinx_boussinesq_solid.py: the two-point load's block [−1, 1]² × [−0.5, 0.5] solved by
  // dolfinx on 12 288 tetrahedra (VTK_LAGRANGE_TETRAHEDRON, order 1) with Boussinesq's
  // displacement on its boundary, the stress L2-projected to P1. Cut by z = 0 — a layer of the
  // mesh's vertices, written at z = −6.9e-18 — and by an oblique plane: the built-in cut's frame
  // and, at every cut point, the closed form's in-plane stress Eᵀ·σ·E to the error of a P1
  // stress on this mesh (measured: 2.3 % and 3.2 % of the largest component; the P3 solution
  // gives 2.3 % too, so it is the P1 representation of a 1/ρ² field at h = 0.125), with no
  // repair.
  const CubeLoadCase loads = two_point_load();
  const auto closed_form = [&](const TensorField2& f) {
    return [&f, &loads](Vec2 p) {
      return in_plane_part(loads.stress_at(f.frame.to_world(p)), f.frame);
    };
  };
  ReadOptions o;
  o.cut = SolidCut{{0, 0, 0}, {0, 0, 1}};
  const TensorField2 z = read_tensor_field(writers("dolfinx_solid.pvd"), o);
  const PlaneFrame builtin = parse_axis_plane("z=0", 1.0).frame;
  EXPECT_EQ(length(z.frame.origin - builtin.origin) + length(z.frame.e1 - builtin.e1) +
                length(z.frame.e2 - builtin.e2),
            0);
  EXPECT_EQ(z.mesh.points.size(), 17u * 17u);  // the vertex layer's own nodes, once each
  EXPECT_LT(worst_relative_error(z, closed_form(z), everywhere), 0.03);
  o.cut = SolidCut{{0, 0, -0.1}, {0.3, 0.2, 1}};
  const TensorField2 oblique = read_tensor_field(writers("dolfinx_solid.pvd"), o);
  EXPECT_LT(worst_relative_error(oblique, closed_form(oblique), everywhere), 0.04);
  for (const TensorField2* f : {&z, &oblique})
    for (const std::string& n : f->notes) {
      EXPECT_EQ(n.find("welded"), std::string::npos) << n;
      EXPECT_EQ(n.find("removed"), std::string::npos) << n;
    }
}

// The area of a field's triangles and the length of the edges only one of them uses (its
// perimeter when the mesh conforms: a hanging point adds the side it hangs on).
std::pair<double, double> area_and_boundary(const TensorField2& f) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  double area = 0;
  for (const auto& t : f.mesh.triangles) {
    area += 0.5 * std::abs(cross(f.mesh.points[t[1]] - f.mesh.points[t[0]],
                                 f.mesh.points[t[2]] - f.mesh.points[t[0]]));
    for (std::size_t k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  }
  double boundary = 0;
  for (const auto& [e, count] : uses)
    if (count == 1) boundary += length(f.mesh.points[e.first] - f.mesh.points[e.second]);
  return {area, boundary};
}

TEST(WriterFixtures, MeshioMixedSolidInXdmfAndExodus) {
  // meshio_solid.py: hexahedra beside tetrahedra in one XDMF "Mixed" topology and in two Exodus
  // blocks (HEX8, TETRA4, six nodal stress variables), an exact linear stress. Cut across the
  // interface: the section's area and perimeter (no point hangs where the tetrahedra split the
  // hexahedra's faces), the in-plane stress Eᵀ·σ·E exact at every cut point, no repair.
  const auto sigma = [](Vec3 p) {
    return Stress3{1 + p.y, 0.5 - p.x, 0.2 * p.x + 0.3 * p.y, 0.25, -0.4, 0.1};
  };
  const struct {
    SolidCut cut;
    double area, perimeter;
  } cases[] = {{{{0, 0, 0.37}, {0, 0, 1}}, 1.0, 4.0},
               {{{1.3, 0, 0}, {1, 2, 0}}, std::sqrt(1.25), 2 + 2 * std::sqrt(1.25)}};
  for (const char* file : {"meshio_solid.xdmf", "meshio_solid.exo"})
    for (const auto& c : cases) {
      SCOPED_TRACE(file);
      ReadOptions o;
      o.cut = c.cut;
      const TensorField2 f = read_tensor_field(writers(file), o);
      const auto [area, boundary] = area_and_boundary(f);
      EXPECT_NEAR(area, c.area, 1e-12);
      EXPECT_NEAR(boundary, c.perimeter, 1e-12);
      const auto exact = [&](Vec2 p) { return in_plane_part(sigma(f.frame.to_world(p)), f.frame); };
      EXPECT_LT(worst_relative_error(f, exact, everywhere), 1e-12);
      for (const std::string& n : f.notes) {
        EXPECT_EQ(n.find("welded"), std::string::npos) << n;
        EXPECT_EQ(n.find("removed"), std::string::npos) << n;
      }
    }
}

TEST(WriterFixtures, MeshioXdmfTimeSeriesAndExodusComponents) {
  // Exact Lamé values at the nodes, written by meshio: a 2×2 "Matrix" attribute in a Temporal
  // collection (mesh by a //Grid xpointer), and three Exodus nodal variables.
  const TensorField2 x = read_tensor_field(writers("meshio_lame.xdmf"));
  EXPECT_LT(worst_relative_error(
                x, [](Vec2 p) { return lame(p, 1.0); }, everywhere),
            1e-12);
  EXPECT_TRUE(has_note(x, "2x2 row-major")) << notes(x);
  ReadOptions first;
  first.time = "first";
  EXPECT_LT(worst_relative_error(
                read_tensor_field(writers("meshio_lame.xdmf"), first),
                [](Vec2 p) { return lame(p, 0.5); }, everywhere),
            1e-12);
  const TensorField2 e = read_tensor_field(writers("meshio_lame.exo"));
  EXPECT_LT(worst_relative_error(
                e, [](Vec2 p) { return lame(p, 1.0); }, everywhere),
            1e-12);
  EXPECT_TRUE(has_note(e, "joined from the point arrays stress_xx, stress_yy, stress_xy"))
      << notes(e);
}

TEST(WriterFixtures, VtkExodusWriterElementVariables) {
  // VTK's own Exodus writer: the closed form at each triangle's centroid as three element
  // variables, joined and fitted at the points: second order, 0.31 % of the largest stress at
  // the nodes inside, 2.0 % on the inner wall, where 1/r² bends most and a node extrapolates
  // its neighbour's fit (the EXR, a pixel in from the wall, is within 0.9 %).
  const TensorField2 f = read_tensor_field(writers("vtk_lame.exo"));
  EXPECT_TRUE(has_note(f, "0 nodal and 3 element variables")) << notes(f);
  EXPECT_TRUE(has_note(f, "joined from the cell arrays sigma_xx, sigma_yy, sigma_xy")) << notes(f);
  const auto exact = [](Vec2 p) { return lame(p, 1.0); };
  const auto inside = [](Vec2 p) {
    const double r = std::hypot(p.x, p.y);
    return r > 1.01 && r < 1.99;
  };
  EXPECT_LT(worst_relative_error(f, exact, inside), 0.005);
  EXPECT_LT(worst_relative_error(f, exact, everywhere), 0.025);
}

TEST(WriterFixtures, AnHdf5FileAloneNamesItsXdmf) {
  try {
    read_tensor_field(writers("dolfinx_p1.h5"));
    ADD_FAILURE() << "a bare .h5 was read";
  } catch (const InputError& e) {
    EXPECT_NE(e.fix().find("dolfinx_p1.xdmf"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tl
