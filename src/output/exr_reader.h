// exr_reader.h — reads back what ExrWriter wrote: its header as an ExrHeader and its pixels
// band by band into FilmPixels, so crops rendered apart assemble into one file through the
// same writer (tensorloom assemble) in bounded memory: one band of rows at a time.
//
//   ExrReader crop("crops/crop-3.exr");
//   FilmBand band{{0, 128, width, 192}, {}};   // rows 128…191, inside the crop's data window
//   crop.read_band(band);
//
// Half colour is read into float exactly; writing it back as half gives the same bits.
#pragma once

#include <memory>
#include <string>

#include "output/exr_writer.h"

namespace tl {

class ExrReader {
 public:
  // Throws InputError naming `path` for a file that is not an EXR, or not one of ours (no
  // R, G, B, A channels, or data channels other than film.h's).
  explicit ExrReader(const std::string& path);
  ~ExrReader();
  ExrReader(const ExrReader&) = delete;
  ExrReader& operator=(const ExrReader&) = delete;

  const ExrHeader& header() const;
  // Fills band.pixels for band.rect: rows inside the data window, all of its columns.
  void read_band(FilmBand& band);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tl
