// figure_outputs.h — a prepared scene's figure: what goes on the page (figure_layout.h's
// FigureContent) and the files that carry it (.pdf, .svg; .png and .tif too when the scene
// has "annotations").
//
// The render under a figure leaves out the topology layers: their marks become vector paths
// in field coordinates mapped through the scene's camera (groups major-separatrices,
// minor-separatrices, refinement-lines, domain-boundary, wedges, trisectors, boundary-points,
// hanging-nodes inside "topology"), so lines keep their width in points at any zoom.
#pragma once

#include <string>
#include <vector>

#include "figure/figure_canvas.h"
#include "figure/figure_layout.h"
#include "pipeline/prepared_scene.h"

namespace tl {

// Whether `file` is written as a figure page for this scene.
bool is_figure_output(const std::string& file, const SceneDesc& scene);

// The layers without the topology and trajectory overlays (a figure draws them as vectors).
std::vector<PreparedLayer> layers_without_vector_overlays(const std::vector<PreparedLayer>& layers);
bool has_vector_overlay(const std::vector<PreparedLayer>& layers);

// Throws InputError for a scale bar asked of a perspective camera.
FigureContent figure_content(const PreparedScene& prepared);

// Writes the page as `file` (by its extension).
void write_figure(const std::string& file, const FigureDoc& doc, const FigureCanvas& render,
                  const std::string& software);

}  // namespace tl
