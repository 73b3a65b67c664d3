// rgb_image.h — an 8-bit RGB picture written (image_files.h) under its final name only when whole
// (a temporary beside it, renamed: core/atomic_file.h). For the pictures that are not renders:
// a segmentation's (segmentation_png.h), the differences of two renders (difference_png.h).
#pragma once

#include <string>
#include <vector>

namespace tl {

// `rgb`: width·height·3 bytes, row-major from the top. Throws InputError naming `path` when no
// writer takes its extension or writing fails (the temporary is removed).
void write_rgb_image(const std::string& path, int width, int height,
                     const std::vector<unsigned char>& rgb);

}  // namespace tl
