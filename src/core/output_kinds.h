// output_kinds.h — the one table of the files tensorloom writes, by extension: what each kind
// is, whether a render streams it, whether a farm's crops assemble into it, whether it is a
// figure page. Every place that picks a writer or checks an output name asks here (the render
// command's outputs, the farm's and the assembly's, the figure pages, the preview writer), so a
// new format is one row below plus its writer.
//
//   output_kind("Poster.TIFF")        == OutputKind::kTiff
//   output_format(OutputKind::kTiff).extension == ".tif"
//   output_kinds_help()                "use .exr (colour and data), .png or .tif (preview), …"
#pragma once

#include <array>
#include <optional>
#include <string>

#include "core/file_names.h"

namespace tl {

enum class OutputKind { kExr, kPng, kTiff, kPdf, kSvg };

struct OutputFormat {
  OutputKind kind;
  const char* extension;  // the canonical one, with its dot
  const char* alias;      // another extension of the same kind ("" for none)
  bool preview;           // a raster preview of the colour (OpenImageIO)
  bool page;              // always a figure page (a preview is one only with annotations)
  bool assembles;         // a farm's crops assemble into it
};

inline constexpr std::array<OutputFormat, 5> kOutputFormats{{
    {OutputKind::kExr, ".exr", "", false, false, true},
    {OutputKind::kPng, ".png", "", true, false, true},
    {OutputKind::kTiff, ".tif", ".tiff", true, false, true},
    {OutputKind::kPdf, ".pdf", "", false, true, false},
    {OutputKind::kSvg, ".svg", "", false, true, false},
}};

static_assert(
    [] {
      for (std::size_t i = 0; i < kOutputFormats.size(); ++i)
        if (static_cast<std::size_t>(kOutputFormats[i].kind) != i) return false;
      return true;
    }(),
    "kOutputFormats is in OutputKind order");

inline const OutputFormat& output_format(OutputKind kind) {
  return kOutputFormats[static_cast<std::size_t>(kind)];
}

// The kind of `file` by its extension (case-insensitive); none for an extension we do not write.
inline std::optional<OutputKind> output_kind(const std::string& file) {
  const std::string e = lowercase_extension(file);
  for (const OutputFormat& f : kOutputFormats)
    if (e == f.extension || (*f.alias && e == f.alias)) return f.kind;
  return std::nullopt;
}

// The fix of an unknown output name: every kind we write, in words.
inline const char* output_kinds_help() {
  return "use .exr (colour and data), .png or .tif (preview), .pdf or .svg (figure)";
}

// The fix of an output an assembly cannot write.
inline const char* assembly_kinds_help() {
  return "an assembly writes .exr, .png and .tif; render figures (.pdf, .svg) from the scene "
         "itself";
}

}  // namespace tl
