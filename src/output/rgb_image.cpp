#include "output/rgb_image.h"

#include <cstdio>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/error.h"
#include "core/image_files.h"

namespace tl {

void write_rgb_image(const std::string& path, int width, int height,
                     const std::vector<unsigned char>& rgb) {
  TL_CHECK(width > 0 && height > 0 &&
               rgb.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3,
           "width·height·3 bytes");
  const std::string temporary = temporary_name_keeping_extension(path);
  std::string error;
  auto out = create_image_writer(path, temporary, {width, height, 3, false, {}}, error);
  if (out) error = out->write_rows(0, height, false, rgb.data());
  if (out && error.empty()) error = out->close();
  if (!out || !error.empty()) {
    out.reset();
    std::remove(temporary.c_str());
    throw InputError(path, "", "writing the image failed: " + error,
                     "check the file name (.png or .tif), the folder and free space");
  }
  commit_temporary(temporary, path);
}

}  // namespace tl
