// exodus_reader.h — Exodus II (.e, .exo: MOOSE, Cubit, Sierra, meshio) through the Exodus II
// library from Debian (libexodusii-dev, on NetCDF; classic and netCDF-4 files).
//
// Read: the nodes (2-D or 3-D coordinates), every element block of planar cells — TRI/TRI3,
// TRI6, QUAD/QUAD4/SHELL4, QUAD8, QUAD9 (Exodus orders their nodes as VTK does) — with bars,
// beams and trusses skipped and counted, and solid blocks (TETRA, HEX, WEDGE, PYRAMID)
// refused (cut them first); nodal variables as point arrays and element variables as cell
// arrays, at one time step (time_steps.h: the last by default). Exodus keeps each stress
// component as its own scalar variable (stress_xx, …): named_components.h joins them.
#pragma once

#include <string>

#include "sources/vtk_dataset.h"

namespace tl {

// Throws InputError naming the file and the block or variable.
VtkDataset read_exodus(const std::string& file, const std::string& time);

}  // namespace tl
