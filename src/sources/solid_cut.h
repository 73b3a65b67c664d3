// solid_cut.h — a 3-D solid of tetrahedra cut by a plane into a conforming planar mesh
// (`field.cut`, `--cut origin=x,y,z,normal=a,b,c`), the way the paper analyses "planar cuts of
// the volumetric datasets".
//
// Each tetrahedron the plane crosses gives its section, a triangle or a quadrilateral (split
// along its shorter diagonal); a section's corners are points on the tetrahedron's edges, one
// point per mesh edge (keyed by the edge), so neighbouring sections share them and the cut
// conforms. A mesh vertex on the plane (its signed distance within 1e-9 of the solid's extent)
// is a point of its own, shared by every edge through it: a plane through a layer of vertices
// gives no coincident points and no slivers. A tetrahedron that only touches the plane (at a
// vertex or an edge) gives nothing; a face in the plane is given once, by the tetrahedron on
// the plane's positive side (by the one below where there is none above: a boundary face). Point
// arrays are interpolated linearly along each cut edge (exact for a linear field); cell arrays
// follow their cell. The tensors are then read as for any planar dataset (vtk_dataset.h): in world
// axes, projected into the plane.
//
// Read so far: tetrahedra (VTK_TETRA, 10) from .vtu, .pvtu, .pvd and legacy .vtk files; other
// solid cells are refused, naming the type.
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
};

// "origin=x,y,z,normal=a,b,c" → a cut; throws InputError naming `where` for anything else.
SolidCut parse_solid_cut(const std::string& text, const std::string& where);

// The solid's tetrahedra cut by the plane. Throws InputError (naming `file`) when the dataset
// has no tetrahedra, or the plane misses them.
VtkDataset cut_solid(const VtkDataset& solid, const SolidCut& cut, const std::string& file);

}  // namespace tl
