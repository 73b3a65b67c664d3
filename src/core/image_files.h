// image_files.h — PNG and TIFF files, written and read row by row: PNG written by libpng
// (png_file.h), TIFF written and every image read through OpenImageIO, loaded only when a run
// needs it. OpenImageIO brings about 200 shared libraries with it (its codecs:
// OpenCV, GDAL, DCMTK, x265, …); loading them is most of a short run's time (0.4 of 0.5 s for
// `tensorloom --version`, measured with perf: the dynamic linker's symbol lookups and page
// faults), so it lives in a plugin (`libtensorloom-images.so`, image_plugin.cpp) that this file
// opens with dlopen at the first image — and an EXR-only run never does.
//
//   const ImagePlugin& images = image_plugin();   // throws InputError if it cannot be found
//   std::string error;
//   std::unique_ptr<ImageFileWriter> w = images.create_writer("a.tif", "a.tmp.tif", spec, error);
//   std::unique_ptr<ImageFileWriter> p = create_image_writer("a.png", "a.tmp.png", spec, error);
//
// Found, in order: the file $TENSORLOOM_IMAGE_PLUGIN names, the folder of the program or module
// holding this code, its ../lib/tensorloom, the build's src/ folder and the install prefix's
// lib/tensorloom; only a plugin of the same kImagePluginAbi is taken (the plugin and its users
// are built together). Nothing crosses the boundary as an exception: errors come back as text.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace tl {

struct ImageAttribute {
  std::string name;
  std::variant<std::string, float, int> value;
};

struct ImageFileSpec {
  int width = 0, height = 0, channels = 0;
  bool sixteen_bit = false;                // the file's samples (8 bits otherwise)
  std::vector<ImageAttribute> attributes;  // OpenImageIO's names ("Software", "png:…")
};

class ImageFileWriter {
 public:
  virtual ~ImageFileWriter() = default;
  // Rows [y0, y1) of 8-bit (`sixteen_bit_data` false) or 16-bit samples, converted to the
  // file's. Returns an error text, empty on success.
  virtual std::string write_rows(int y0, int y1, bool sixteen_bit_data, const void* data) = 0;
  virtual std::string close() = 0;  // an error text, empty on success
};

class ImageFileReader {
 public:
  virtual ~ImageFileReader() = default;
  // Size, channels and sample width; its attributes through string_attribute().
  virtual const ImageFileSpec& spec() const = 0;
  virtual std::string string_attribute(const std::string& name) const = 0;  // "" when absent
  virtual std::string read_rows(int y0, int y1, bool sixteen_bit_data, void* data) = 0;
};

// The plugin's entry points; `abi` is kImagePluginAbi of the build that made it.
struct ImagePlugin {
  int abi = 0;
  // Writes `temporary` as the format `format_path`'s extension names; null and `error` set on
  // failure.
  std::unique_ptr<ImageFileWriter> (*create_writer)(const std::string& format_path,
                                                    const std::string& temporary,
                                                    const ImageFileSpec& spec,
                                                    std::string& error) = nullptr;
  // Samples as stored: alpha never premultiplied on reading. Null and `error` set on failure.
  std::unique_ptr<ImageFileReader> (*open_reader)(const std::string& path,
                                                  std::string& error) = nullptr;
};
inline constexpr int kImagePluginAbi = 1;

// Loaded on the first call (thread-safe); throws InputError naming where it looked.
const ImagePlugin& image_plugin();

// A writer of `temporary` in the format `format_path`'s extension names: a PNG by libpng
// (png_file.h, no plugin loaded), any other through the plugin. Null and `error` set on failure;
// throws InputError as image_plugin() does when a TIFF needs the plugin and it is not found.
std::unique_ptr<ImageFileWriter> create_image_writer(const std::string& format_path,
                                                     const std::string& temporary,
                                                     const ImageFileSpec& spec, std::string& error);

}  // namespace tl

// The plugin's one exported symbol.
extern "C" const tl::ImagePlugin* tensorloom_image_plugin();
