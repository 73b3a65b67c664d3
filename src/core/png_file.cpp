// png_file.cpp — the PNG writer of png_file.h on libpng.
//
// libpng reports an error by longjmp to the setjmp of the call that failed. Every libpng call
// here sits in one of three small steps (write_header, write_row, finish) that set the jump point
// first and hold no object with a destructor between it and the calls, so a jump only returns
// false; after one the writer is failed and only destroyed.
#include "core/png_file.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

namespace tl {
namespace {

struct PngText {
  std::string key, text;
};

// The chunks the spec's attributes ask for (the table of png_file.h).
struct PngChunks {
  bool srgb = false;
  std::optional<double> x_resolution, y_resolution;
  double metres_per_unit = 0.0254;  // ResolutionUnit "in" (OpenImageIO's default)
  int compression_level = -1;       // -1: libpng's
  int filter = -1;                  // -1: libpng's
  std::vector<PngText> texts;
};

bool is_ascii(const std::string& s) {
  for (const char c : s)
    if (static_cast<unsigned char>(c) > 0x7F) return false;
  return true;
}

// One attribute into `chunks`; an error text when the writer does not know it or its value.
std::string add_attribute(const ImageAttribute& a, PngChunks& chunks) {
  const auto* text = std::get_if<std::string>(&a.value);
  const auto* number = std::get_if<float>(&a.value);
  const auto* integer = std::get_if<int>(&a.value);
  if (a.name == "oiio:ColorSpace" && text && *text == "sRGB") {
    chunks.srgb = true;
  } else if (a.name == "oiio:UnassociatedAlpha" && integer && *integer == 1) {
    // PNG's alpha is unassociated by definition: nothing to write.
  } else if ((a.name == "XResolution" || a.name == "YResolution") && number && *number > 0) {
    (a.name[0] == 'X' ? chunks.x_resolution : chunks.y_resolution) = *number;
  } else if (a.name == "ResolutionUnit" && text && (*text == "in" || *text == "cm")) {
    chunks.metres_per_unit = *text == "in" ? 0.0254 : 0.01;
  } else if (a.name == "png:compressionLevel" && integer && *integer >= 0 && *integer <= 9) {
    chunks.compression_level = *integer;
  } else if (a.name == "png:filter" && integer && *integer >= 0) {
    chunks.filter = *integer;
  } else if (text && (a.name == "Software" || a.name == "ImageDescription" ||
                      a.name.find(':') != std::string::npos)) {
    // PNG's own keyword for a description; keywords are 1 to 79 Latin-1 characters.
    const std::string key = a.name == "ImageDescription" ? "Description" : a.name;
    if (key.size() > 79 || !is_ascii(key)) return "the text key '" + key + "' is not a PNG keyword";
    chunks.texts.push_back({key, *text});
  } else {
    return "the PNG writer does not write the attribute '" + a.name + "' (or not that value)";
  }
  return {};
}

int color_type(int channels) {
  switch (channels) {
    case 1:
      return PNG_COLOR_TYPE_GRAY;
    case 2:
      return PNG_COLOR_TYPE_GRAY_ALPHA;
    case 3:
      return PNG_COLOR_TYPE_RGB;
    default:
      return PNG_COLOR_TYPE_RGB_ALPHA;
  }
}

class PngWriter final : public ImageFileWriter {
 public:
  PngWriter(std::FILE* file, const ImageFileSpec& spec) : file_(file), spec_(spec) {
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, this, &PngWriter::on_error,
                                   &PngWriter::on_warning);
    if (png_) info_ = png_create_info_struct(png_);
  }
  ~PngWriter() override {
    png_destroy_write_struct(png_ ? &png_ : nullptr, info_ ? &info_ : nullptr);
    if (file_) std::fclose(file_);
  }

  // Writes the header and the chunks before the pixels; an error text, empty on success.
  std::string start(const PngChunks& chunks) {
    if (!png_ || !info_) return "libpng could not allocate its writer";
    std::vector<png_text> texts(chunks.texts.size());
    for (std::size_t i = 0; i < texts.size(); ++i) {
      const PngText& t = chunks.texts[i];
      texts[i].compression =
          is_ascii(t.text) ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
      texts[i].key = const_cast<char*>(t.key.c_str());  // libpng copies, never writes
      texts[i].text = const_cast<char*>(t.text.c_str());
      texts[i].text_length = texts[i].compression == PNG_TEXT_COMPRESSION_NONE ? t.text.size() : 0;
      texts[i].itxt_length = texts[i].compression == PNG_TEXT_COMPRESSION_NONE ? 0 : t.text.size();
    }
    return write_header(chunks, texts) ? std::string() : failure();
  }

  std::string write_rows(int y0, int y1, bool sixteen_bit_data, const void* data) override {
    if (failed_) return failure();
    if (y0 != next_row_ || y1 < y0 || y1 > spec_.height)
      return "rows " + std::to_string(y0) + " to " + std::to_string(y1) + " out of order (row " +
             std::to_string(next_row_) + " is next)";
    const std::size_t samples =
        static_cast<std::size_t>(spec_.width) * static_cast<std::size_t>(spec_.channels);
    const std::size_t data_row_bytes = samples * (sixteen_bit_data ? 2 : 1);
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (int y = y0; y < y1; ++y) {
      const unsigned char* row = bytes + static_cast<std::size_t>(y - y0) * data_row_bytes;
      if (!write_row(file_row(row, samples, sixteen_bit_data))) return failure();
      ++next_row_;
    }
    return {};
  }

  std::string close() override {
    if (failed_) return failure();
    if (next_row_ != spec_.height)
      return "closed after " + std::to_string(next_row_) + " of " + std::to_string(spec_.height) +
             " rows";
    if (!finish()) return failure();
    std::FILE* f = file_;
    file_ = nullptr;
    if (std::fclose(f) != 0) return std::string("closing the file failed: ") + std::strerror(errno);
    return {};
  }

 private:
  bool write_header(const PngChunks& chunks, std::vector<png_text>& texts) {
    if (setjmp(png_jmpbuf(png_))) return false;
    png_set_write_fn(png_, this, &PngWriter::write_data, &PngWriter::flush_data);
    png_set_IHDR(png_, info_, static_cast<png_uint_32>(spec_.width),
                 static_cast<png_uint_32>(spec_.height), spec_.sixteen_bit ? 16 : 8,
                 color_type(spec_.channels), PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (chunks.compression_level >= 0) png_set_compression_level(png_, chunks.compression_level);
    if (chunks.filter >= 0) png_set_filter(png_, PNG_FILTER_TYPE_BASE, chunks.filter);
    if (chunks.srgb) png_set_sRGB_gAMA_and_cHRM(png_, info_, PNG_sRGB_INTENT_PERCEPTUAL);
    if (chunks.x_resolution || chunks.y_resolution) {
      const double x = chunks.x_resolution.value_or(*chunks.y_resolution);
      const double y = chunks.y_resolution.value_or(x);
      png_set_pHYs(png_, info_, static_cast<png_uint_32>(std::lround(x / chunks.metres_per_unit)),
                   static_cast<png_uint_32>(std::lround(y / chunks.metres_per_unit)),
                   PNG_RESOLUTION_METER);
    }
    if (!texts.empty()) png_set_text(png_, info_, texts.data(), static_cast<int>(texts.size()));
    png_write_info(png_, info_);
    return true;
  }

  bool write_row(const unsigned char* row) {
    if (setjmp(png_jmpbuf(png_))) return false;
    png_write_row(png_, row);
    return true;
  }

  bool finish() {
    if (setjmp(png_jmpbuf(png_))) return false;
    png_write_end(png_, info_);
    return true;
  }

  // One row of the data in the file's sample width: 16-bit PNG samples are big-endian; 8-bit
  // data widens by 257 (255 → 65535), 16-bit data narrows to the nearest step (x · 257 → x).
  const unsigned char* file_row(const unsigned char* row, std::size_t samples, bool sixteen_data) {
    if (!spec_.sixteen_bit && !sixteen_data) return row;
    row_.resize(samples * (spec_.sixteen_bit ? 2 : 1));
    for (std::size_t i = 0; i < samples; ++i) {
      uint16_t v = 0;
      if (sixteen_data)
        std::memcpy(&v, row + 2 * i, 2);
      else
        v = static_cast<uint16_t>(row[i] * 257);
      if (spec_.sixteen_bit) {
        row_[2 * i] = static_cast<unsigned char>(v >> 8);
        row_[2 * i + 1] = static_cast<unsigned char>(v & 0xFF);
      } else {
        row_[i] = static_cast<unsigned char>((v * 255u + 32767u) / 65535u);
      }
    }
    return row_.data();
  }

  std::string failure() const { return error_.empty() ? "libpng failed without a reason" : error_; }

  static void on_error(png_structp png, png_const_charp message) {
    auto* self = static_cast<PngWriter*>(png_get_error_ptr(png));
    self->failed_ = true;
    self->error_ = !self->io_error_.empty()
                       ? "writing the file failed: " + self->io_error_
                       : std::string("libpng: ") + (message ? message : "no message");
    png_longjmp(png, 1);
  }
  // libpng's own stdio writer says "Write Error"; this one keeps the system's reason (a full
  // disk, a file size limit) for the message.
  static void write_data(png_structp png, png_bytep data, std::size_t length) {
    auto* self = static_cast<PngWriter*>(png_get_io_ptr(png));
    if (std::fwrite(data, 1, length, self->file_) == length) return;
    self->io_error_ = std::strerror(errno);
    png_error(png, "write error");
  }
  static void flush_data(png_structp png) {
    auto* self = static_cast<PngWriter*>(png_get_io_ptr(png));
    if (std::fflush(self->file_) == 0) return;
    self->io_error_ = std::strerror(errno);
    png_error(png, "flush error");
  }
  static void on_warning(png_structp, png_const_charp) {}  // benign (chunk order, gamma)

  std::FILE* file_ = nullptr;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  ImageFileSpec spec_;
  int next_row_ = 0;
  bool failed_ = false;
  std::string error_;
  std::string io_error_;            // the system's reason of a failed write
  std::vector<unsigned char> row_;  // a row converted to the file's sample width
};

}  // namespace

std::unique_ptr<ImageFileWriter> create_png_writer(const std::string& path,
                                                   const ImageFileSpec& spec, std::string& error) {
  if (spec.width <= 0 || spec.height <= 0 || spec.channels < 1 || spec.channels > 4) {
    error = "a PNG has 1 to 4 channels and at least one pixel";
    return nullptr;
  }
  PngChunks chunks;
  for (const ImageAttribute& a : spec.attributes)
    if (error = add_attribute(a, chunks); !error.empty()) return nullptr;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) {
    error = std::string("cannot create the file: ") + std::strerror(errno);
    return nullptr;
  }
  auto writer = std::make_unique<PngWriter>(file, spec);
  if (error = writer->start(chunks); !error.empty()) {
    writer.reset();  // closes the file, which holds at most a header: nothing left behind
    std::remove(path.c_str());
    return nullptr;
  }
  return writer;
}

}  // namespace tl
