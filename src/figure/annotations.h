// annotations.h — what a figure shows besides the render: colour bars, a scale bar, legends,
// and where they go. Plain data; the scene key "annotations" (scene_file.cpp) fills it, the
// figure layout (figure_layout.h) places it.
//
//   parameter        JSON key          default         meaning
//   placement        "placement"       "margin-right"  margin-right | margin-bottom (a margin
//                                                      outside the field) | inside-top-left |
//                                                      inside-top-right | inside-bottom-left |
//                                                      inside-bottom-right (over the render,
//                                                      on a white box)
//   font_pt          "font_pt"         8               text size in points (journals: 6–9)
//   color_bars       "color_bars"      true            one per colour-mapped layer or glyph
//                                                      colour (the same map, scalar and range
//                                                      once)
//   scale_bar        "scale_bar"       "auto"          true | false | "auto" (with an
//                                                      orthographic camera)
//   topology_legend  "topology_legend" true            the overlay's symbols, when the scene
//                                                      has a topology layer
//   glyph_legend     "glyph_legend"    true            three sample glyphs at the figure's
//                                                      scale (λ1 = λ2 = +λref; +λref, −λref;
//                                                      −λref) with λref, when the scene has
//                                                      glyphs of one scale (fit "overall")
//                                                      and an orthographic camera
//   line_width_pt    "line_width_pt"   0.75            the topology overlay's lines in the
//                                                      vector outputs (its points scale with
//                                                      the layer's own ratios)
//
// With annotations, PNG and TIFF previews are the figure's page (render, overlay, legends); the
// EXR keeps the render unless "output.annotations_in_exr" (inside-* placements only) burns the
// annotations into its colour (annotation_overlay.h); its data channels never change.
#pragma once

namespace tl {

enum class AnnotationPlacement {
  kMarginRight,
  kMarginBottom,
  kInsideTopLeft,
  kInsideTopRight,
  kInsideBottomLeft,
  kInsideBottomRight
};

inline const char* kAnnotationPlacements[] = {"margin-right",       "margin-bottom",
                                              "inside-top-left",    "inside-top-right",
                                              "inside-bottom-left", "inside-bottom-right"};

enum class Choice { kAuto, kOn, kOff };

struct AnnotationsDesc {
  AnnotationPlacement placement = AnnotationPlacement::kMarginRight;
  double font_pt = 8;
  bool color_bars = true;
  Choice scale_bar = Choice::kAuto;
  bool topology_legend = true, glyph_legend = true;
  double line_width_pt = 0.75;
};

inline bool is_margin(AnnotationPlacement p) {
  return p == AnnotationPlacement::kMarginRight || p == AnnotationPlacement::kMarginBottom;
}

}  // namespace tl
