// quality.h — how good a segmentation is, measured on the field it came from.
//
// Two measures, both reported by `tensorloom segment --json` (key "quality") and asserted by
// the tests (tests/segmentation/test_segmentation_quality.cpp):
//
//   * Line alignment. Every segment of every separatrix and refinement line is probed at its
//     midpoint: the angle between the segment and the eigenvector of the line's own field
//     (major or minor), in degrees, in [0, 90]. Quantiles are weighted by segment length, so a
//     line that crawls across its field in thousands of tiny steps counts by how far it went.
//     Segments whose midpoint is isotropic (λ1 = λ2: no eigenvector) are left out, and so are
//     those whose midpoint lies within the capture radius of a degenerate point (the snap
//     radius, or a merged structure's radius): there a separatrix is the straight ray of the
//     point's linearization, and a line that snaps ends with a straight step into the point —
//     the mesh does not resolve a direction that close (on a coarse FEM mesh the ray is two
//     elements long). Their length is reported as `length_near_points`.
//   * Cell width. A cell's mean width is 2·area / perimeter (a w × L rectangle: wL/(w+L), so a
//     long strip of width w measures ≈ w and a square of side w measures w/2). Widths are given
//     as fractions of the domain width, the longer side of the field's bounding box. A cell is
//     "narrow" below `narrow_fraction` (1 %) of it — at 1024 px about 10 px, too thin to carry
//     a texture or a glyph.
//
// Worked example: a straight line along x in the field T = diag(2, 1) (major eigenvector x)
// measures 0°; labelled minor it measures 90°. A 1 × 0.01 strip in a unit-square domain has
// width 2·0.01/2.02 ≈ 0.0099 < 1 %: narrow.
#pragma once

#include <vector>

#include "field/tensor_field.h"
#include "segmentation/segmentation.h"

namespace tl {

struct LineAlignment {
  int lines = 0;
  double length = 0;              // total length probed
  double length_near_points = 0;  // left out: within a capture radius of a degenerate point
  double p50_degrees = 0, p99_degrees = 0, max_degrees = 0;
  double length_above_2_degrees = 0;  // fraction of length misaligned by more than 2°
};

struct CellWidths {
  double domain_width = 0;              // longer side of the field's bounding box
  double narrow_fraction = 0.01;        // a cell narrower than this × domain_width is narrow
  int cells = 0, narrow = 0;            // all cells
  int free_cells = 0, narrow_free = 0;  // cells that touch no degenerate point
  // Width quantiles over all cells, as fractions of the domain width.
  double p10 = 0, p50 = 0, p90 = 0, min = 0;
};

struct SegmentationQuality {
  LineAlignment separatrices, refinement, all;
  CellWidths widths;
  int longest_line_points = 0;  // the most points any one line has
};

// Mean width 2·area / perimeter of a cell.
double cell_mean_width(const Segmentation& s, const Cell& c);

// Alignment of the given lines with their own fields (boundary lines are skipped); segments
// within `capture` of a point of `points` are left out.
struct CaptureDisc {
  Vec2 centre;
  double radius = 0;
};
LineAlignment line_alignment(const TensorField2& field, const std::vector<const SegLine*>& lines,
                             const std::vector<CaptureDisc>& near_points = {});

SegmentationQuality measure_segmentation_quality(const TensorField2& field, const Segmentation& s);

}  // namespace tl
