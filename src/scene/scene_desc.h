// scene_desc.h — a scene file, validated: what to render and how (plain data; the JSON side is
// scene_file.h).
//
// {
//   "title", "description", "look_for": free text (the gallery shows them; look_for is one
//                   line saying what a reader should see in the figure)
//   "field":        {"builtin": {"load": "two-point", "plane": "z=0.5", "resolution": "257", …}}
//                   or {"file": "stress.vtu", "array": "stress", "components": "xx,yy,xy"}
//                   (relative to the scene file; components: src/sources/tensor_components.h,
//                   or an object naming one array per component: {"xx": "S11", …},
//                   src/sources/named_components.h), "time": a collection's step (a value,
//                   "first" or "last", the default; src/sources/time_steps.h), "cut":
//                   {"origin": [x, y, z], "normal": [a, b, c], "up": [u, v, w]} for a 3-D
//                   solid ("up", optional, fixes the 2-D y axis)
//                   (src/sources/solid_cut.h);
//                   both with "lambda_ref" and "relative_shear_constant": "auto" (default) or
//                   a stress in the field's units (src/field/field_scale.h), and "unit": the
//                   stress unit ("MPa"; default none), printed with the scale and stored in
//                   the EXR header as tensorloom:stressUnit
//   "segmentation": the parameters of params_json.h
//   "cells":        {"d_min": 0, "d_max": 0, "max_angle_degrees": 10, "steiner_spacing": 0,
//                    "corner_angle_degrees": 30}
//   "camera":       {"type": "orthographic", "margin": 0.05}  frames the domain, or
//                   {"type": "orthographic", "eye": [x,y,z], "target": [..], "up": [..],
//                    "width": w}  or
//                   {"type": "perspective", "eye": [..], "target": [..], "up": [..],
//                    "fov_degrees": 30}
//   "film":         {"width": 1024, "height": 0 (from the camera's aspect), "spp": 4, "seed": 0,
//                    "crop": [x0, y0, x1, y1] (half-open pixels), "tile": 32,
//                    "background": [r, g, b, a], "data_channels": true, "tracer": "packets",
//                    "scalar_channels": ["von_mises", …] (more EXR channels, computed from
//                    λ1, λ2 as they are written: any scalar of field/scalar.h but the four
//                    already written),
//                    "embree_kernels": "avx2" (at most: the same bits on every x86-64-v3
//                    machine) | "native" (Embree's widest: bits per CPU; render_settings.h),
//                    "dpi": 300, "size_mm": [w, h] (h 0: from the aspect), "print":
//                    "single-column" | "double-column" | "a0-portrait" | "a0-landscape",
//                    "phase_memory_mb": 2800 (per stripe phase solve; beyond it the phase's
//                    period is raised by octaves, its forks ending 2^j stripes at once)}
//                   (print size: src/scene/print_size.h; the dpi also converts "period_mm")
//   "layers":       [{"type": "debug", "view": "cell-id"}, {"preset": "stripes-major"}, …]
//                   bottom to top (kinds and keys: src/shading/layer.h and the file of each
//                   kind); a "preset" loads materials/<name>.json and the other keys of the
//                   entry override it
//   "glyphs":       {"placement": "barycentroids", "scale": 0, "thickness": 0.4, "mapping": {…},
//                    "color": {"scalar": "tauR", "map": "light-dark-blue", "range": [0, 1]},
//                    "shadows": false, …}  (src/glyphs/glyph_placement.h, glyph_style.h);
//                   absent: no glyphs
//   "post":         {"opacity": {"scalar": "tauR", "invert": true, "strength": 1, "range": …},
//                    "blur": {"scalar": "tauR", "invert": true, "radius_px": 6, "range": …}}
//                   (src/post/scalar_blur.h); a blurred render holds its window in memory
//   "annotations":  {"placement": "margin-right", "font_pt": 8, "color_bars": true,
//                    "scale_bar": "auto", "topology_legend": true, "line_width_pt": 0.75}
//                   (src/figure/annotations.h): colour bars, scale bar and legends in PDF/SVG
//                   figures and in the previews; "field.length_unit" labels the scale bar
//   "output":       {"files": ["default.exr", "default.png"], "compression": "zip",
//                    "cache_dir": "", "cache_limit_mb": 500, "annotations_in_exr": false}
//                    (relative to the working directory; the cache is trimmed to its limit,
//                    least recently used files first)
// }
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "cells/cell_geometry.h"
#include "field/field_scale.h"
#include "figure/annotations.h"
#include "glyphs/glyph_placement.h"
#include "glyphs/glyph_style.h"
#include "post/scalar_blur.h"
#include "render/film.h"
#include "render/render_settings.h"
#include "segmentation/segmentation.h"
#include "shading/layer.h"
#include "sources/builtin_field.h"

namespace tl {

struct FieldDesc {
  std::string file;  // empty: the built-in field
  std::string array;
  std::string components;  // "" = by count; else e.g. "xx,yy,zz,xy" (tensor_components.h),
                           // or arrays per component "xx=S11,yy=S22,xy=S12" (named_components.h)
  std::string time;        // a collection's time step: "" (the last), "first", or a value
  std::vector<double> cut_origin, cut_normal;  // a solid's plane cut (both, or neither)
  std::vector<double> cut_up;                  // the cut's in-plane y direction (optional)
  BuiltinField builtin;
  FieldScaleParams scale;   // "lambda_ref", "relative_shear_constant": "auto" or a stress
  std::string unit;         // the stress unit ("MPa", "psi", …), for summaries and legends
  std::string length_unit;  // the domain's length unit ("mm"), for the scale bar
};

struct CameraDesc {
  bool perspective = false;
  double margin = 0.05;  // framing: this fraction of the domain's extent on every side
  std::optional<Vec3> eye, target;
  Vec3 up{0, 1, 0};
  double width = 0;  // orthographic: world units across the image (0: frame the domain)
  double fov_degrees = 30;
};

struct FilmDesc {
  int width = 1024, height = 0;  // height 0: from the framing's aspect ratio
  int spp = 4;
  uint64_t seed = 0;
  std::optional<PixelRect> crop;
  int tile = 32;
  Rgba background;  // premultiplied (the file gives straight RGBA)
  bool data_channels = true;
  std::vector<Scalar> scalar_channels;  // EXR channels computed from λ1, λ2 (exr_writer.h)
  // Pixels per inch on paper: the previews' resolution tags, the PDF/SVG page size, the EXR's
  // xDensity, and lengths in millimetres (period_mm of a layer). Resolved with the print size
  // (print_size.h), so it is the one the width was derived from or derived from the width.
  double dpi = 300;
  std::array<double, 2> size_mm{0, 0};  // as asked (0: not asked); print_size.h resolves
  Tracer tracer = Tracer::kPackets;
  EmbreeKernels embree_kernels = EmbreeKernels::kAvx2;
  // The memory one stripe phase's solve may take (phase/phase_setup.h, 0.7 kB a vertex of the
  // phase mesh): a period finer than a phase mesh of that size carries is raised by whole
  // octaves, and its forks end 2^j stripes at once (the render says so). 2800 MB: 4 M vertices,
  // enough for 8 px stripes over a 257² field at 2048 px; Fig. 4a at 8192 px needs 13.3 GB.
  double phase_memory_mb = 2800;
};

struct GlyphsDesc {
  GlyphPlacementParams placement;
  GlyphStyle style;
};

struct PostDesc {
  std::optional<OpacityParams> opacity;  // applied first
  std::optional<BlurParams> blur;
};

struct OutputDesc {
  std::vector<std::string> files;
  std::string compression = "zip";
  std::string cache_dir;        // empty: the default cache folder
  double cache_limit_mb = 500;  // the cache folder is trimmed to this (pipeline/cache_folder.h)
  // The annotations (inside-* placements) burnt into the EXR's colour; data channels unchanged.
  bool annotations_in_exr = false;
};

struct SceneDesc {
  std::string path;  // the scene file
  std::string hash;  // of the validated scene, hex
  // The scene as read: the file's JSON after the overrides, presets expanded (keys sorted) —
  // what `hash` hashes, and what a render's provenance records (pipeline/provenance.h).
  std::string resolved;
  // The same without film.crop: one for every crop of one image (the farm's render identity).
  std::string image_hash;
  std::string title, description, look_for;
  FieldDesc field;
  SegmentationParams segmentation;
  CellParams cells;
  CameraDesc camera;
  FilmDesc film;
  std::vector<Layer> layers;
  std::optional<GlyphsDesc> glyphs;  // none: no glyphs
  PostDesc post;
  std::optional<AnnotationsDesc> annotations;  // none: figures carry the overlay only
  OutputDesc output;
};

}  // namespace tl
