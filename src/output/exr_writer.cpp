#include "output/exr_writer.h"

#include <algorithm>
#include <stdexcept>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <OpenEXR/ImfVecAttribute.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/error.h"

namespace tl {
namespace {

const std::map<std::string, Imf::Compression>& compressions() {
  static const std::map<std::string, Imf::Compression> m{{"none", Imf::NO_COMPRESSION},
                                                         {"zip", Imf::ZIP_COMPRESSION},
                                                         {"zips", Imf::ZIPS_COMPRESSION},
                                                         {"piz", Imf::PIZ_COMPRESSION},
                                                         {"rle", Imf::RLE_COMPRESSION}};
  return m;
}

Imf::PixelType pixel_type(ChannelType t) {
  return t == ChannelType::kHalf ? Imf::HALF : t == ChannelType::kFloat ? Imf::FLOAT : Imf::UINT;
}

// The header's scalar channels of a band, computed from each pixel's λ1, λ2 into `values` (one
// plane a scalar) and added to the frame buffer.
void insert_scalar_channels(const ExrHeader& h, const FilmBand& band, std::vector<float>& values,
                            Imf::FrameBuffer& fb) {
  const std::size_t n = band.pixels.size();
  values.resize(n * h.scalar_channels.size());
  for (std::size_t k = 0; k < h.scalar_channels.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const FilmPixel& p = band.pixels[i];
      Eigen2 e;
      e.lambda1 = p.lambda1, e.lambda2 = p.lambda2;
      const bool hit = p.cell_id != kNoCell || p.glyph_id != kNoCell;
      values[k * n + i] =
          hit ? static_cast<float>(scalar_value(h.scalar_channels[k], e,
                                                compute_invariants(e, h.relative_shear_constant)))
              : 0.0f;
    }
    const std::size_t xs = sizeof(float), ys = xs * static_cast<std::size_t>(band.rect.width());
    char* base = reinterpret_cast<char*>(values.data() + k * n) -
                 (static_cast<std::ptrdiff_t>(band.rect.x0) * static_cast<std::ptrdiff_t>(xs) +
                  static_cast<std::ptrdiff_t>(band.rect.y0) * static_cast<std::ptrdiff_t>(ys));
    fb.insert(to_string(h.scalar_channels[k]), Imf::Slice(Imf::FLOAT, base, xs, ys));
  }
}

}  // namespace

std::vector<DataChannel> extra_channels_of(const ExrHeader& h) {
  std::vector<DataChannel> out;
  for (const DataChannel& c : kExtraChannels)
    if (std::find(h.extra_channels.begin(), h.extra_channels.end(), c.name) !=
        h.extra_channels.end())
      out.push_back(c);
  for (const std::string& name : h.extra_channels)
    if (std::none_of(std::begin(kExtraChannels), std::end(kExtraChannels),
                     [&](const DataChannel& c) { return name == c.name; }))
      throw std::invalid_argument("no extra channel named " + name);
  return out;
}

bool is_exr_compression(const std::string& name) {
  return compressions().count(name) > 0;
}

struct ExrWriter::Impl {
  std::string path, temporary;
  ExrHeader header;
  std::unique_ptr<Imf::TiledOutputFile> file;
  int next_tile_row = 0;
  std::vector<Imath::half> rgba;  // the band's colour as half, interleaved
  std::vector<float> scalars;     // the band's scalar channels, one plane after another
  bool committed = false;
};

ExrWriter::ExrWriter(const std::string& path, const ExrHeader& h) : impl_(new Impl) {
  impl_->path = path;
  impl_->temporary = temporary_name_keeping_extension(path);
  impl_->header = h;
  const PixelRect& w = h.window;
  Imf::Header header(Imath::Box2i({0, 0}, {h.width - 1, h.height - 1}),
                     Imath::Box2i({w.x0, w.y0}, {w.x1 - 1, w.y1 - 1}), 1.0f, {0, 0}, 1.0f,
                     Imf::INCREASING_Y, compressions().at(h.compression));
  header.setTileDescription(Imf::TileDescription(
      static_cast<unsigned>(h.tile_size), static_cast<unsigned>(h.tile_size), Imf::ONE_LEVEL));
  for (const char* c : {"R", "G", "B", "A"}) header.channels().insert(c, Imf::Channel(Imf::HALF));
  if (h.data_channels)
    for (const DataChannel& c : kDataChannels)
      header.channels().insert(c.name, Imf::Channel(pixel_type(c.type)));
  for (const DataChannel& c : extra_channels_of(h))
    header.channels().insert(c.name, Imf::Channel(pixel_type(c.type)));
  for (Scalar sc : h.scalar_channels)
    header.channels().insert(to_string(sc), Imf::Channel(Imf::FLOAT));
  header.insert("software", Imf::StringAttribute(h.software));
  header.insert("tensorloom:sceneHash", Imf::StringAttribute(h.scene_hash));
  if (!h.note.empty()) header.insert("tensorloom:note", Imf::StringAttribute(h.note));
  if (!h.provenance.empty())
    header.insert("tensorloom:provenance", Imf::StringAttribute(h.provenance));
  if (!h.render_identity.empty())
    header.insert("tensorloom:renderIdentity", Imf::StringAttribute(h.render_identity));
  header.insert("tensorloom:seed", Imf::StringAttribute(std::to_string(h.seed)));
  header.insert("samplesPerPixel", Imf::IntAttribute(h.samples_per_pixel));
  header.insert("tensorloom:lambdaRef", Imf::DoubleAttribute(h.lambda_ref));
  header.insert("tensorloom:relativeShearConstant",
                Imf::DoubleAttribute(h.relative_shear_constant));
  if (!h.stress_unit.empty())
    header.insert("tensorloom:stressUnit", Imf::StringAttribute(h.stress_unit));
  Imf::addXDensity(header, static_cast<float>(h.dpi));
  header.insert("tensorloom:sizeMm",
                Imf::V2fAttribute(Imath::V2f(static_cast<float>(h.width / h.dpi * 25.4),
                                             static_cast<float>(h.height / h.dpi * 25.4))));
  // Imath matrices act on row vectors (p·M), so the row-major column-vector matrices are
  // stored transposed (pbrt's convention for these attributes).
  const auto matrix = [](const std::array<double, 16>& a) {
    Imath::M44f m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        m[c][r] = static_cast<float>(a[static_cast<std::size_t>(4 * r + c)]);
    return Imf::M44fAttribute(m);
  };
  header.insert("worldToCamera", matrix(h.world_to_camera));
  header.insert("worldToNDC", matrix(h.world_to_ndc));
  // The same in double: single precision cannot say where a mesh placed at 10^9 is (its
  // translation's floats are 64 apart); readers that know them prefer these.
  const auto matrix_d = [](const std::array<double, 16>& a) {
    Imath::M44d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[c][r] = a[static_cast<std::size_t>(4 * r + c)];
    return Imf::M44dAttribute(m);
  };
  header.insert("tensorloom:worldToCamera", matrix_d(h.world_to_camera));
  header.insert("tensorloom:worldToNDC", matrix_d(h.world_to_ndc));
  const auto& f = h.plane_frame;
  header.insert(
      "tensorloom:planeFrame",
      Imf::M33dAttribute(Imath::M33d(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8])));
  try {
    impl_->file = std::make_unique<Imf::TiledOutputFile>(impl_->temporary.c_str(), header,
                                                         Imf::globalThreadCount());
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("cannot create the EXR file: ") + e.what(),
                     "check that the folder exists and is writable");
  }
}

ExrWriter::~ExrWriter() {
  if (impl_ && !impl_->committed) {
    impl_->file.reset();
    std::error_code ec;
    std::filesystem::remove(impl_->temporary, ec);
  }
}

void ExrWriter::write_band(const FilmBand& band) {
  Impl& s = *impl_;
  // Slices address pixel (x, y) of the data window at base + x·xs + y·ys; the band holds rows
  // band.rect.y0… of the window, so the base is moved back by the band's origin. The float
  // colour is converted to half by OpenEXR.
  const std::size_t xs = sizeof(FilmPixel);
  const std::size_t ys = xs * static_cast<std::size_t>(band.rect.width());
  const char* origin = reinterpret_cast<const char*>(band.pixels.data());
  const std::ptrdiff_t shift =
      static_cast<std::ptrdiff_t>(band.rect.x0) * static_cast<std::ptrdiff_t>(xs) +
      static_cast<std::ptrdiff_t>(band.rect.y0) * static_cast<std::ptrdiff_t>(ys);
  const auto base = [&](std::size_t offset) { return const_cast<char*>(origin) + offset - shift; };
  Imf::FrameBuffer fb;
  // Colour: converted to half here (OpenEXR converts types only when reading), interleaved.
  s.rgba.resize(4 * band.pixels.size());
  for (std::size_t i = 0; i < band.pixels.size(); ++i) {
    const FilmPixel& p = band.pixels[i];
    s.rgba[4 * i] = Imath::half(p.r), s.rgba[4 * i + 1] = Imath::half(p.g);
    s.rgba[4 * i + 2] = Imath::half(p.b), s.rgba[4 * i + 3] = Imath::half(p.a);
  }
  const std::size_t hx = 4 * sizeof(Imath::half),
                    hy = hx * static_cast<std::size_t>(band.rect.width());
  char* half_base = reinterpret_cast<char*>(s.rgba.data()) -
                    (static_cast<std::ptrdiff_t>(band.rect.x0) * static_cast<std::ptrdiff_t>(hx) +
                     static_cast<std::ptrdiff_t>(band.rect.y0) * static_cast<std::ptrdiff_t>(hy));
  const char* names[4] = {"R", "G", "B", "A"};
  for (std::size_t c = 0; c < 4; ++c)
    fb.insert(names[c], Imf::Slice(Imf::HALF, half_base + c * sizeof(Imath::half), hx, hy));
  if (s.header.data_channels)
    for (const DataChannel& c : kDataChannels)
      fb.insert(c.name, Imf::Slice(c.type == ChannelType::kUint ? Imf::UINT : Imf::FLOAT,
                                   base(c.offset), xs, ys));
  for (const DataChannel& c : extra_channels_of(s.header))
    fb.insert(c.name, Imf::Slice(c.type == ChannelType::kUint ? Imf::UINT : Imf::FLOAT,
                                 base(c.offset), xs, ys));
  insert_scalar_channels(s.header, band, s.scalars, fb);
  try {
    const int ts = s.header.tile_size;
    const int row0 = (band.rect.y0 - s.header.window.y0) / ts;
    const int row1 = (band.rect.y1 - 1 - s.header.window.y0) / ts;
    TL_CHECK(row0 == s.next_tile_row && (band.rect.y0 - s.header.window.y0) % ts == 0 &&
                 band.rect.x0 == s.header.window.x0 && band.rect.x1 == s.header.window.x1,
             "EXR bands arrive in order, aligned to the tile rows, all columns");
    s.file->setFrameBuffer(fb);
    s.file->writeTiles(0, s.file->numXTiles() - 1, row0, row1);
    s.next_tile_row = row1 + 1;
  } catch (const std::logic_error&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(s.path, "", std::string("cannot write the EXR file: ") + e.what(),
                     "check the free disk space");
  }
}

void ExrWriter::commit() {
  Impl& s = *impl_;
  try {
    s.file.reset();  // writes the offset table and closes the file
  } catch (const std::exception& e) {
    throw InputError(s.path, "", std::string("cannot finish the EXR file: ") + e.what(),
                     "check the free disk space");
  }
  commit_temporary(s.temporary, s.path);
  s.committed = true;
}

}  // namespace tl
