// image_plugin.cpp — the OpenImageIO side of image_files.h, built as the plugin
// libtensorloom-images.so. Thin by design: specs and rows in, error texts out.
#include <OpenImageIO/imageio.h>

#include "core/image_files.h"

namespace tl {
namespace {

OIIO::TypeDesc sample_type(bool sixteen_bit) {
  return sixteen_bit ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
}

class OiioWriter final : public ImageFileWriter {
 public:
  explicit OiioWriter(std::unique_ptr<OIIO::ImageOutput> out) : out_(std::move(out)) {}
  ~OiioWriter() override {
    if (out_) out_->close();
  }
  std::string write_rows(int y0, int y1, bool sixteen_bit_data, const void* data) override {
    return out_->write_scanlines(y0, y1, 0, sample_type(sixteen_bit_data), data) ? "" : error();
  }
  std::string close() override {
    const bool ok = out_->close();
    const std::string e = ok ? "" : error();
    out_.reset();
    return e;
  }

 private:
  std::string error() {
    const std::string e = out_->geterror();
    return e.empty() ? "the writer gave no reason" : e;
  }
  std::unique_ptr<OIIO::ImageOutput> out_;
};

class OiioReader final : public ImageFileReader {
 public:
  explicit OiioReader(std::unique_ptr<OIIO::ImageInput> in) : in_(std::move(in)) {
    const OIIO::ImageSpec& s = in_->spec();
    spec_.width = s.width, spec_.height = s.height, spec_.channels = s.nchannels;
    spec_.sixteen_bit = s.format == OIIO::TypeDesc::UINT16;
  }
  const ImageFileSpec& spec() const override { return spec_; }
  std::string string_attribute(const std::string& name) const override {
    return in_->spec().get_string_attribute(name);
  }
  std::string read_rows(int y0, int y1, bool sixteen_bit_data, void* data) override {
    if (in_->read_scanlines(0, 0, y0, y1, 0, 0, spec_.channels, sample_type(sixteen_bit_data),
                            data))
      return "";
    const std::string e = in_->geterror();
    return e.empty() ? "the reader gave no reason" : e;
  }

 private:
  std::unique_ptr<OIIO::ImageInput> in_;
  ImageFileSpec spec_;
};

std::unique_ptr<ImageFileWriter> create_writer(const std::string& format_path,
                                               const std::string& temporary,
                                               const ImageFileSpec& spec, std::string& error) {
  OIIO::ImageSpec s(spec.width, spec.height, spec.channels, sample_type(spec.sixteen_bit));
  for (const ImageAttribute& a : spec.attributes)
    std::visit([&](const auto& v) { s.attribute(a.name, v); }, a.value);
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(format_path);
  if (!out) {
    error = "no image writer for this file name";
    return nullptr;
  }
  if (!out->open(temporary, s)) {
    error = out->geterror();
    return nullptr;
  }
  return std::make_unique<OiioWriter>(std::move(out));
}

std::unique_ptr<ImageFileReader> open_reader(const std::string& path, std::string& error) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // as written: no premultiplication
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    error = OIIO::geterror();
    return nullptr;
  }
  return std::make_unique<OiioReader>(std::move(in));
}

const ImagePlugin kPlugin{kImagePluginAbi, &create_writer, &open_reader};

}  // namespace
}  // namespace tl

extern "C" __attribute__((visibility("default"))) const tl::ImagePlugin* tensorloom_image_plugin() {
  return &tl::kPlugin;
}
