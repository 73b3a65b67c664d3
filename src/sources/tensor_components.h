// tensor_components.h — which stress component each value of a tensor tuple is.
//
// FEM codes and their converters disagree on the order of a stress tuple. The layouts read
// without being told (by the array's component count):
//
//   | count | order                       | who writes it                         | frame        |
//   |-------|-----------------------------|---------------------------------------|--------------|
//   | 3     | xx, yy, xy                  | meshio, FreeFEM, most 2-D codes       | in-plane     |
//   | 4     | xx, yy, zz, xy              | plane-strain / axisymmetric codes     | in-plane     |
//   | 6     | xx, yy, zz, xy, yz, xz      | VTK's symmetric order (ParaView)      | world, 3-D   |
//   | 9     | xx, xy, xz, yx, …, zz       | full 3×3, row-major                   | world, 3-D   |
//
// Any other order is named explicitly, one name per component, comma-separated
// (`--components xx,yy,xy,zz` on the command line, `"components"` in a scene's field):
// xx yy zz xy yx xz zx yz zy, or `_` for a value to ignore. Abaqus' 2-D S is
// `xx,yy,zz,xy`; a 2×2 row-major tuple is `xx,xy,yx,yy` (xy and yx are averaged).
//
// Frame: a layout that names a component with z off the diagonal (xz, zx, yz, zy) is in world
// axes and is projected into the field's plane (Eᵀ·T·E); any other layout is in the plane's own
// frame (x its first axis, y its second: for a z = c cut the world's x and y), and zz — the
// stress normal to the plane — is ignored.
//
// Worked example: the 4-tuple (1, 2, 9, 0.5) in the default 4-layout is σxx = 1, σyy = 2,
// σxy = 0.5 (σzz = 9 ignored); named `xx,xy,yx,yy` it is σxx = 1, σxy = (2 + 9)/2, σyy = 0.5.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "field/tensor_field.h"

namespace tl {

enum class Component { kXX, kYY, kZZ, kXY, kYX, kXZ, kZX, kYZ, kZY, kIgnored };

struct ComponentLayout {
  std::vector<Component> order;
  bool world_axes = false;  // projected from 3-D world axes (else in the plane's frame)
};

// "xx,yy,xy" → a layout; throws InputError naming `where` and the names that exist.
ComponentLayout parse_component_layout(const std::string& spec, const std::string& file,
                                       const std::string& where);

// The layout read without being told, for 3, 4, 6 or 9 components; throws InputError (naming
// the array and the layouts that exist) for any other count.
ComponentLayout default_component_layout(int components, const std::string& file,
                                         const std::string& array);

// The layout of an array read without being told, checked against its values (`tuples` of
// `components` each), so that no padded or transposed layout is read silently as another:
//   - 9 values whose 3×3 reading is not symmetric (beyond 1e-6 of the array's largest value):
//     dolfinx's VTKFile pads a 2×2 tensor as `xx xy yx yy 0 0 0 0 0`; when values 5–9 are zero
//     and 2 = 3 that is how it is read (a 3×3 reading puts yx as σxz and yy as σyx: principal
//     stresses off by half and more); any other asymmetric 3×3 is refused, naming the tuple;
//   - 4 values whose second and third agree on every tuple (and are not all zero) are a 2×2
//     row-major `xx xy yx yy` (plane-strain `xx yy zz xy` never has σyy = σzz everywhere).
// `note` says which reading was taken when it is not the default one (else it is left empty).
ComponentLayout checked_component_layout(int components, const std::vector<double>& values,
                                         const std::string& file, const std::string& array,
                                         std::string& note);

// One tuple as a 3×3 tensor, row-major, in the layout's axes (zero where the layout has none).
std::array<double, 9> tuple_as_3x3(const double* values, const ComponentLayout& layout);

// One tuple as a 2-D tensor in the plane (`frame` is used only for world-axes layouts).
SymTensor2 tensor_from_tuple(const double* values, const ComponentLayout& layout,
                             const PlaneFrame& frame);

// "xx, yy, xy" — for messages and the field's notes.
std::string to_string(const ComponentLayout& layout);

}  // namespace tl
