// solid_cut.h — a 3-D solid cut by a plane into a conforming planar mesh (`field.cut`,
// `--cut origin=x,y,z,normal=a,b,c`), the way the paper analyses "planar cuts of the
// volumetric datasets".
//
// Cells: tetrahedra, voxels, hexahedra, wedges and pyramids, and their quadratic and Lagrange
// kinds by their corners (vtk_cells.h), mixed, from every reader (.vtu, .pvtu, .pvd, legacy
// .vtk, XDMF, Exodus). Each cell the plane crosses gives its section: the points where the
// plane crosses its edges (and its vertices on the plane), ordered around their centroid — a
// convex polygon, fanned into triangles. One point per mesh edge (keyed by the edge) and per
// on-plane vertex, so neighbouring sections share them and the cut conforms; a plane through a
// layer of vertices gives no coincident points and no slivers. A cell that only touches the
// plane (at a vertex or an edge) gives nothing; a face in the plane is given once, by the cell
// on the plane's positive side (by the one below where there is none above: a boundary face).
// Mixed meshes conform too: where tetrahedra split a hexahedron's, wedge's or pyramid's
// quadrilateral face by a diagonal, the plane's point on that diagonal joins the other cell's
// section (tetrahedra are cut first, so it exists). Point arrays are interpolated linearly
// along each cut edge (exact for a linear field); cell arrays follow their cell. The tensors
// are then read as for any planar dataset (vtk_dataset.h) in the cut's frame (cut_frame):
// world axes projected into the plane, Eᵀ·σ·E, with the traction left out of it, |σ·n|,
// reported.
//
// Worked example: the tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1) cut by z = 0.5 gives the
// triangle (0.5,0,0.5) (0,0.5,0.5) (0,0,0.5), area 1/8, each corner halfway along an edge from
// vertex 3.
#pragma once

#include <string>

#include "field/vec.h"
#include "sources/vtk_dataset.h"

namespace tl {

struct SolidCut {
  Vec3 origin{0, 0, 0};
  Vec3 normal{0, 0, 1};
  Vec3 up{0, 0, 0};  // the in-plane direction of the 2-D y axis; zero: chosen (cut_frame)
};

// The 2-D frame of the cut, right-handed about the normal (e1 × e2 = n) except where it keeps
// the built-in cuts' axes. Its origin is the point of the plane nearest the world's origin, so
// a cut z = c has the world's (x, y) as its coordinates. Without `up`: a plane normal to an axis
// takes the built-in cuts' axes (z: (x, y), y: (x, z), x: (y, z)); any other plane takes the
// world axis least aligned with its normal, projected into it, as e1. With `up`: e2 is `up`
// projected into the plane, e1 = e2 × n. Throws InputError when `up` is along the normal.
PlaneFrame cut_frame(const SolidCut& cut, const std::string& where);

// "origin=x,y,z,normal=a,b,c[,up=u,v,w]" → a cut; throws InputError naming `where` for
// anything else.
SolidCut parse_solid_cut(const std::string& text, const std::string& where);

// The solid's cells cut by the plane. Throws InputError (naming `file`) when the dataset has no
// volume cells, or the plane misses them.
VtkDataset cut_solid(const VtkDataset& solid, const SolidCut& cut, const std::string& file);

}  // namespace tl
