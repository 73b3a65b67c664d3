#include "sources/hdf5_data.h"

#include <hdf5.h>

#include "core/error.h"
#include "core/input_file.h"

namespace tl {
namespace {

// Closes an HDF5 handle on scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

}  // namespace

Hdf5Files::~Hdf5Files() {
  for (const auto& [path, id] : open_) H5Fclose(static_cast<hid_t>(id));
}

Hdf5Array Hdf5Files::read(const std::string& h5_path, const std::string& dataset,
                          const std::string& where, std::size_t max_values) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are ours to report, not printed
  auto it = open_.find(h5_path);
  if (it == open_.end()) {
    const std::string what = not_a_regular_file(h5_path);
    if (!what.empty() && what != "does not exist")  // a FIFO would block H5Fopen
      throw InputError(referrer_, where, "the HDF5 file " + h5_path + " " + what,
                       "give the .h5 file itself");
    const hid_t f = H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0)
      throw InputError(referrer_, where, "cannot open the HDF5 file " + h5_path,
                       "keep the .h5 file beside the .xdmf (the path is relative to it)");
    it = open_.emplace(h5_path, static_cast<long long>(f)).first;
  }
  const hid_t file = static_cast<hid_t>(it->second);
  const std::string name = h5_path + ":" + dataset;
  if (H5Lexists(file, dataset.c_str(), H5P_DEFAULT) <= 0)
    throw InputError(referrer_, where, "no dataset " + dataset + " in " + h5_path,
                     "the .h5 file does not match the .xdmf; write both again");
  const Handle d{H5Dopen2(file, dataset.c_str(), H5P_DEFAULT), H5Dclose};
  if (d.id < 0) throw InputError(referrer_, where, "cannot open " + name, "");
  const Handle space{H5Dget_space(d.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  if (rank < 1 || rank > 4)
    throw InputError(referrer_, where, name + " has rank " + std::to_string(rank),
                     "tensorloom reads datasets of rank 1 to 4");
  hsize_t dims[4] = {0, 0, 0, 0};
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
  Hdf5Array out;
  std::size_t count = 1;
  for (int k = 0; k < rank; ++k) {
    out.dims.push_back(static_cast<std::size_t>(dims[k]));
    count *= static_cast<std::size_t>(dims[k]);
    if (count > max_values)
      throw InputError(referrer_, where, name + " holds more values than the file can describe",
                       "the .h5 file does not match the .xdmf");
  }
  const Handle type{H5Dget_type(d.id), H5Tclose};
  const H5T_class_t cls = H5Tget_class(type.id);
  if (cls != H5T_INTEGER && cls != H5T_FLOAT)
    throw InputError(referrer_, where, name + " is not numeric", "");
  out.values.resize(count);
  if (count > 0 &&
      H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()) < 0)
    throw InputError(referrer_, where, "cannot read " + name, "the .h5 file may be truncated");
  return out;
}

}  // namespace tl
