// pvd_reader.h — ParaView collections (.pvd): a list of datasets by time step and part.
//
// FEniCSx's VTKFile, ParaView's "Save Data" of a time series and many solvers write
//   <VTKFile type="Collection"><Collection>
//     <DataSet timestep="0" part="0" file="out000000.pvtu"/> …
// The steps are the distinct `timestep` values in increasing order (a missing one counts as
// 0); a step with several parts (one file per part) is read as their union. The files are
// relative to the .pvd. Reading the files is the caller's (read_field.cpp): any of the formats
// tensorloom reads may be named.
#pragma once

#include <string>
#include <vector>

namespace tl {

struct CollectionStep {
  double time = 0;
  std::vector<std::string> files;  // resolved against the .pvd's folder, in part order
};

// Throws InputError naming the .pvd and the line of a bad <DataSet>.
std::vector<CollectionStep> read_pvd(const std::vector<char>& bytes, const std::string& file);

}  // namespace tl
