// image_files.cpp — finding and loading the image plugin (image_files.h).
#include "core/image_files.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "core/error.h"
#include "core/output_kinds.h"
#include "core/png_file.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPluginFile = "libtensorloom-images.so";

// The folder of the program or shared object this code is part of.
[[maybe_unused]] fs::path folder_of_this_code() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&image_plugin), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const fs::path self = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : self.parent_path();
}

[[maybe_unused]] std::vector<fs::path> plugin_candidates() {  // (unused when linked)
  std::vector<fs::path> c;
  if (const char* p = std::getenv("TENSORLOOM_IMAGE_PLUGIN"); p && *p) c.emplace_back(p);
  if (const fs::path here = folder_of_this_code(); !here.empty()) {
    c.push_back(here / kPluginFile);
    c.push_back(here / ".." / "lib" / "tensorloom" / kPluginFile);
  }
  c.push_back(fs::path(TENSORLOOM_PLUGIN_BUILD_DIR) / kPluginFile);
  c.push_back(fs::path(TENSORLOOM_PLUGIN_INSTALL_DIR) / kPluginFile);
  return c;
}

const ImagePlugin* load_plugin(std::string& looked) {
#ifdef TENSORLOOM_IMAGE_PLUGIN_LINKED  // the sanitizer builds (src/CMakeLists.txt says why)
  (void)looked;
  return tensorloom_image_plugin();
#else
  for (const fs::path& candidate : plugin_candidates()) {
    looked += (looked.empty() ? "" : ", ") + candidate.lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(candidate, ec)) continue;
    void* handle = dlopen(candidate.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!handle) {
      looked += std::string(" (") + dlerror() + ")";
      continue;
    }
    using Entry = const ImagePlugin* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "tensorloom_image_plugin"));
    const ImagePlugin* plugin = entry ? entry() : nullptr;
    if (plugin && plugin->abi == kImagePluginAbi) return plugin;  // kept loaded for the process
    looked += " (another build's)";
    dlclose(handle);
  }
  return nullptr;
#endif
}

}  // namespace

const ImagePlugin& image_plugin() {
  static std::once_flag once;
  static const ImagePlugin* plugin = nullptr;
  static std::string looked;
  std::call_once(once, [] { plugin = load_plugin(looked); });
  if (!plugin)
    throw InputError("", "PNG and TIFF files",
                     std::string("the image plugin ") + kPluginFile +
                         " of this build was not found (looked at " + looked + ")",
                     "build or install tensorloom whole, or name the file in "
                     "TENSORLOOM_IMAGE_PLUGIN");
  return *plugin;
}

std::unique_ptr<ImageFileWriter> create_image_writer(const std::string& format_path,
                                                     const std::string& temporary,
                                                     const ImageFileSpec& spec,
                                                     std::string& error) {
  if (output_kind(format_path) == OutputKind::kPng)
    return create_png_writer(temporary, spec, error);
  return image_plugin().create_writer(format_path, temporary, spec, error);
}

}  // namespace tl
