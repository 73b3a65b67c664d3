// named_components.h — a stress given as one scalar array per component, joined into one
// tensor array. Exodus keeps every component as its own variable (MOOSE's stress_xx, …), and
// converted Abaqus or CalculiX results carry S11, S22, S12.
//
// Told (`--components xx=S11,yy=S22,xy=S12`, or in a scene `"components": {"xx": "S11", …}`):
// the arrays named are joined, point arrays before cell arrays. Not told: scalar arrays named
//   PREFIX + xx, yy, xy [zz, yz, xz]     stress_xx, sigma_yy, Sxy, S_xz
//   PREFIX + 11, 22, 12 [33, 23, 13]     S11, S22, S12 (Abaqus)
//   PREFIX + _0, _1, …                   stress_0, stress_1, stress_2 (a split tuple)
// with a prefix that says stress (names_stress below) are joined when they are the only such
// group and no tensor array is named like stress already. xx, yy, xy give a 3-component
// tensor in the plane's frame; all six give VTK's symmetric order in world axes (projected
// into the plane); _0 … _k−1 give a k-component tuple read by its count (tensor_components.h).
// The dataset's notes say which arrays were joined.
#pragma once

#include <string>

#include "sources/vtk_dataset.h"

namespace tl {

// Names FEM codes give their stress arrays (compared lower-case): "stress", "sigma",
// "cauchy_stress", Abaqus' "S", and any name holding "stress" or "sigma" — never a strain.
bool names_stress(const std::string& name);
// Strain arrays ("strain", "eps…") are never guessed: their eigenvectors are not the stress's.
bool names_strain(const std::string& name);

// True when `components` is a per-array spec ("xx=S11,…") rather than a layout ("xx,yy,xy").
bool names_component_arrays(const std::string& components);

// Joins the arrays `spec` names; returns the joined array's name. Throws InputError naming a
// missing array and the arrays that exist.
std::string join_named_components(VtkDataset& ds, const std::string& spec, const std::string& file);

// Joins the one group of stress component arrays, if there is one (see above).
void join_recognised_components(VtkDataset& ds);

}  // namespace tl
