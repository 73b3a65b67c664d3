// hdf5_data.h — reads one numeric dataset of an HDF5 file (XDMF's heavy data), through the
// HDF5 library (Debian's libhdf5-dev, serial), as doubles: HDF5 converts any integer or float
// type on reading. Errors name the .h5 file, the dataset and the XDMF file that named it.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace tl {

struct Hdf5Array {
  std::vector<std::size_t> dims;  // the dataset's shape, slowest first
  std::vector<double> values;     // row-major
};

// Opens each file once; closes them all when destroyed. Not thread-safe (HDF5 serial is not).
class Hdf5Files {
 public:
  explicit Hdf5Files(std::string referrer) : referrer_(std::move(referrer)) {}
  ~Hdf5Files();
  Hdf5Files(const Hdf5Files&) = delete;
  Hdf5Files& operator=(const Hdf5Files&) = delete;

  // `where`: the place in the referring file, for errors. At most `max_values` values.
  Hdf5Array read(const std::string& h5_path, const std::string& dataset, const std::string& where,
                 std::size_t max_values);

 private:
  std::string referrer_;
  std::map<std::string, long long> open_;  // path → hid_t
};

}  // namespace tl
