#include "output/rgb_image.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/error.h"

namespace tl {

void write_rgb_image(const std::string& path, int width, int height,
                     const std::vector<unsigned char>& rgb) {
  TL_CHECK(width > 0 && height > 0 &&
               rgb.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3,
           "width·height·3 bytes");
  const std::string temporary = temporary_name_keeping_extension(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError(path, "", "no image writer for this file name", "use .png or .tif");
  const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  if (!out->open(temporary, spec) || !out->write_image(OIIO::TypeDesc::UINT8, rgb.data()) ||
      !out->close()) {
    std::remove(temporary.c_str());
    throw InputError(path, "", "writing the image failed: " + out->geterror(),
                     "check the folder and free space");
  }
  commit_temporary(temporary, path);
}

}  // namespace tl
