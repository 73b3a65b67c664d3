#include "output/exr_reader.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include <cstdlib>

#include "core/check.h"
#include "core/error.h"

namespace tl {

struct ExrReader::Impl {
  std::string path;
  ExrHeader header;
  std::unique_ptr<Imf::InputFile> file;
};

namespace {

template <class A>
const A* attribute(const Imf::Header& h, const char* name) {
  return h.findTypedAttribute<A>(name);
}

// The standard single-precision matrix, or tensorloom's double one beside it where present.
std::array<double, 16> matrix(const Imf::Header& h, const char* name) {
  std::array<double, 16> out{};
  if (const auto* d =
          attribute<Imf::M44dAttribute>(h, (std::string("tensorloom:") + name).c_str())) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(4 * r + c)] = d->value()[c][r];
    return out;
  }
  if (const auto* a = attribute<Imf::M44fAttribute>(h, name))
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(4 * r + c)] = a->value()[c][r];
  return out;
}

std::string compression_name(Imf::Compression c) {
  switch (c) {
    case Imf::NO_COMPRESSION:
      return "none";
    case Imf::ZIPS_COMPRESSION:
      return "zips";
    case Imf::PIZ_COMPRESSION:
      return "piz";
    case Imf::RLE_COMPRESSION:
      return "rle";
    default:
      return "zip";
  }
}

}  // namespace

ExrReader::ExrReader(const std::string& path) : impl_(new Impl) {
  impl_->path = path;
  try {
    impl_->file = std::make_unique<Imf::InputFile>(path.c_str(), Imf::globalThreadCount());
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("cannot read the EXR file: ") + e.what(),
                     "check that it exists and was written by tensorloom render");
  }
  const Imf::Header& h = impl_->file->header();
  ExrHeader& out = impl_->header;
  const Imath::Box2i& display = h.displayWindow();
  const Imath::Box2i& data = h.dataWindow();
  out.width = display.max.x + 1, out.height = display.max.y + 1;
  out.window = {data.min.x, data.min.y, data.max.x + 1, data.max.y + 1};
  for (const char* c : {"R", "G", "B", "A"})
    if (!h.channels().findChannel(c))
      throw InputError(path, std::string("channel ") + c, "missing",
                       "assemble the EXR files tensorloom render wrote");
  out.data_channels = h.channels().findChannel(kDataChannels[0].name) != nullptr;
  if (out.data_channels)
    for (const DataChannel& c : kDataChannels)
      if (!h.channels().findChannel(c.name))
        throw InputError(path, std::string("channel ") + c.name, "missing",
                         "assemble the EXR files tensorloom render wrote");
  for (const DataChannel& c : kExtraChannels)
    if (h.channels().findChannel(c.name)) out.extra_channels.push_back(c.name);
  for (const std::string& name : scalar_names()) {
    Scalar sc;
    if (!is_data_channel(name) && h.channels().findChannel(name.c_str()) && parse_scalar(name, sc))
      out.scalar_channels.push_back(sc);
  }
  out.tile_size = h.hasTileDescription() ? static_cast<int>(h.tileDescription().ySize) : 64;
  out.compression = compression_name(h.compression());
  if (const auto* a = attribute<Imf::StringAttribute>(h, "software")) out.software = a->value();
  if (const auto* a = attribute<Imf::StringAttribute>(h, "tensorloom:sceneHash"))
    out.scene_hash = a->value();
  if (const auto* a = attribute<Imf::StringAttribute>(h, "tensorloom:note")) out.note = a->value();
  if (const auto* a = attribute<Imf::StringAttribute>(h, "tensorloom:provenance"))
    out.provenance = a->value();
  if (const auto* a = attribute<Imf::StringAttribute>(h, "tensorloom:renderIdentity"))
    out.render_identity = a->value();
  if (const auto* a = attribute<Imf::StringAttribute>(h, "tensorloom:seed"))
    out.seed = std::strtoull(a->value().c_str(), nullptr, 10);
  if (const auto* a = attribute<Imf::IntAttribute>(h, "samplesPerPixel"))
    out.samples_per_pixel = a->value();
  if (const auto* a = attribute<Imf::DoubleAttribute>(h, "tensorloom:lambdaRef"))
    out.lambda_ref = a->value();
  if (const auto* a = attribute<Imf::DoubleAttribute>(h, "tensorloom:relativeShearConstant"))
    out.relative_shear_constant = a->value();
  if (const auto* a = attribute<Imf::StringAttribute>(h, "tensorloom:stressUnit"))
    out.stress_unit = a->value();
  if (Imf::hasXDensity(h)) out.dpi = Imf::xDensity(h);
  out.world_to_camera = matrix(h, "worldToCamera");
  out.world_to_ndc = matrix(h, "worldToNDC");
  if (const auto* a = attribute<Imf::M33dAttribute>(h, "tensorloom:planeFrame"))
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c)
        out.plane_frame[3 * r + c] = a->value()[static_cast<int>(r)][static_cast<int>(c)];
}

ExrReader::~ExrReader() = default;

const ExrHeader& ExrReader::header() const {
  return impl_->header;
}

void ExrReader::read_band(FilmBand& band) {
  Impl& s = *impl_;
  const PixelRect& w = s.header.window;
  // OpenEXR reads whole rows of the data window: the band spans its columns.
  TL_CHECK(band.rect.x0 == w.x0 && band.rect.x1 == w.x1 && band.rect.y0 >= w.y0 &&
               band.rect.y1 <= w.y1 && band.rect.height() > 0,
           "a band read from an EXR is rows of its data window, all its columns");
  band.pixels.assign(
      static_cast<std::size_t>(band.rect.width()) * static_cast<std::size_t>(band.rect.height()),
      FilmPixel{});
  // As in ExrWriter: slices address pixel (x, y) at base + x·xs + y·ys.
  const std::size_t xs = sizeof(FilmPixel);
  const std::size_t ys = xs * static_cast<std::size_t>(band.rect.width());
  char* origin = reinterpret_cast<char*>(band.pixels.data());
  const std::ptrdiff_t shift =
      static_cast<std::ptrdiff_t>(band.rect.x0) * static_cast<std::ptrdiff_t>(xs) +
      static_cast<std::ptrdiff_t>(band.rect.y0) * static_cast<std::ptrdiff_t>(ys);
  const auto base = [&](std::size_t offset) { return origin + offset - shift; };
  Imf::FrameBuffer fb;
  fb.insert("R", Imf::Slice(Imf::FLOAT, base(offsetof(FilmPixel, r)), xs, ys));
  fb.insert("G", Imf::Slice(Imf::FLOAT, base(offsetof(FilmPixel, g)), xs, ys));
  fb.insert("B", Imf::Slice(Imf::FLOAT, base(offsetof(FilmPixel, b)), xs, ys));
  fb.insert("A", Imf::Slice(Imf::FLOAT, base(offsetof(FilmPixel, a)), xs, ys));
  if (s.header.data_channels)
    for (const DataChannel& c : kDataChannels)
      fb.insert(c.name, Imf::Slice(c.type == ChannelType::kUint ? Imf::UINT : Imf::FLOAT,
                                   base(c.offset), xs, ys));
  for (const DataChannel& c : extra_channels_of(s.header))
    fb.insert(c.name, Imf::Slice(c.type == ChannelType::kUint ? Imf::UINT : Imf::FLOAT,
                                 base(c.offset), xs, ys));
  try {
    s.file->setFrameBuffer(fb);
    s.file->readPixels(band.rect.y0, band.rect.y1 - 1);
  } catch (const std::exception& e) {
    throw InputError(s.path, "", std::string("cannot read the EXR pixels: ") + e.what(),
                     "the file may be truncated: render this crop again");
  }
}

}  // namespace tl
