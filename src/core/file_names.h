// file_names.h — small helpers on file names.
#pragma once

#include <string>

namespace tl {

// The extension of `path` with its dot, lower-cased: "out/Poster.EXR" → ".exr" ("" if none).
std::string lowercase_extension(const std::string& path);

}  // namespace tl
