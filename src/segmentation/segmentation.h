// segmentation.h — cells of the integral topological graph, refined by eigenvalue criteria
// (paper §4; Auer et al. 2011). Plain data in, plain data out; CGAL stays inside the stage.
//
// The steps (docs/segmentation.md explains the rules in full):
//   1. topology: degenerate points and the separatrices of both fields (src/topology/);
//   2. all separatrices and the domain boundary go into one planar arrangement with exact
//      predicates and constructions; dangling pieces (lines that stop inside a face) are
//      pruned; the bounded faces inside the domain are the cells;
//   3. split: a cell whose scalar variation exceeds `accuracy` (a fraction of τ_R's range
//      over the field, or of λ_ref for a stress), or whose area exceeds `max_area`, is split by a
//      tensorline seeded inside it and traced both ways to its boundary — unless it is smaller than
//      `min_area`, narrower than `min_width` (mean width 2·area/perimeter) or holds fewer than
//      three mesh vertices; uniformity: a cell more elongated than `max_aspect`
//      is split across its long axis; repeated until no cell splits (`max_iterations`);
//   4. merge: two cells separated only by refinement edges are joined when their union
//      still meets the criteria (separatrices are never deleted: topology is preserved);
//   5. classify: quad (four sides alternating major/minor, no degenerate point, not on the
//      boundary), boundary, degenerate (touching or holding a degenerate point), other.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "field/field_scale.h"
#include "field/scalar.h"
#include "topology/topology_graph.h"

namespace tl {

struct RefineParams {
  // The paper's two (§4): relative shear τ_R and the maximum shear stress τ.
  std::vector<Scalar> scalars = {Scalar::kTauR, Scalar::kTau};
  // The largest in-cell variation: of τ_R, as a fraction of its range over the field; of a
  // stress (λ1, λ2, τ, trace; det in λ_ref²), as a fraction of λ_ref.
  double accuracy = 0.25;
  double max_area = 0;     // 0: no limit; else cells larger than this are split
  double min_area = 0;     // 0: derived (25 mean mesh triangles); smaller cells never split
  double min_width = 0;    // 0: no limit; else narrower cells (2·area/perimeter) never split
  int max_iterations = 8;  // split rounds (hard limit 64)
  int max_cells = 20000;   // splitting stops when this many cells exist (hard limit 10⁶)
  // Uniformity: cells more elongated (√(λmax/λmin) of their vertices' second moments) are split
  // across their long axis; 0: no limit. 3 cuts the one-point load's long quarter rings into
  // sectors (radial and circular cells, 60 at 257² instead of 36), one glyph each.
  double max_aspect = 3;
  bool merge = true;
  int max_merge_rounds = 8;
  // Evenly spaced lines (Jobard & Lefer 1997): a split line that comes closer than this to a
  // side of its own field is refused. A fraction of the domain's size, the mean side
  // √(width · height) of its bounding box (a square's side; √10 depths for a 10:1 beam, whose
  // length would leave room for only four cells across it); 0: no limit. The default keeps
  // cells of a square domain about 2.5 % of its side apart, 25 px in a 1024-px figure: enough
  // room for a few stripes and a glyph.
  double min_separation = 0.025;
  // Cells narrower (2·area/perimeter) than this fraction of the domain's size are merged with a
  // neighbour across refinement edges even when the union is not homogeneous; 0: never.
  double sliver_width = 0.01;
};

struct SegmentationParams {
  TopologyParams topology;
  RefineParams refine;
  // The field's stress level (field_scale.h), the one the encodings use: unset values are
  // automatic. The segmentation works on the scaled field λ̂ = T / λ_ref with Â = A / λ_ref
  // (scaled_field), so every threshold of the topology, the tracer and the refinement is
  // relative and the cells do not depend on the unit the solver wrote.
  FieldScaleParams scale;
};

enum class LineOrigin { kBoundary, kSeparatrix, kRefinement };
const char* to_string(LineOrigin o);

struct SegLine {
  std::vector<Vec2> points;
  LineOrigin origin = LineOrigin::kSeparatrix;
  EigenField field = EigenField::kMajor;    // meaningless for the boundary
  StopReason stop = StopReason::kBoundary;  // for a refinement line: the forward half's stop
  int from = -1;                            // separatrix: its degenerate point
  int ray = -1;                             // separatrix: the index of its ray at that point

  bool operator==(const SegLine&) const = default;
};

// A maximal path of the arrangement between two nodes, along one set of lines.
struct Chain {
  std::vector<Vec2> points;
  int line = -1;           // the line that decides its kind (boundary > separatrix > refinement)
  std::vector<int> lines;  // all lines running along it (overlaps)

  bool operator==(const Chain&) const = default;
};

struct ChainUse {
  uint32_t chain = 0;
  bool reversed = false;

  bool operator==(const ChainUse&) const = default;
};

enum class SideKind { kBoundary, kMajor, kMinor };
const char* to_string(SideKind k);

struct CellSide {
  SideKind kind = SideKind::kMajor;
  std::vector<Vec2> points;  // in the cell's counter-clockwise order

  bool operator==(const CellSide&) const = default;
};

enum class CellClass { kQuad, kBoundary, kDegenerate, kOther };
const char* to_string(CellClass c);

struct Cell {
  uint32_t id = 0;
  CellClass cls = CellClass::kOther;
  std::vector<ChainUse> outer;               // counter-clockwise
  std::vector<std::vector<ChainUse>> holes;  // clockwise
  std::vector<CellSide> sides;               // of the outer boundary, in order
  double area = 0;
  std::vector<Vec2> hanging_nodes;             // T-junctions on the boundary
  std::vector<int> degenerate_points;          // touching or inside
  std::vector<double> scalar_min, scalar_max;  // per RefineParams::scalars
  bool split_refused = false;  // a split was refused here, or no seed had d_sep of room

  bool operator==(const Cell&) const = default;
};

struct SegmentationStats {
  double seconds_topology = 0, seconds_arrangement = 0, seconds_refine = 0, seconds_total = 0;
  int split_rounds = 0, splits = 0, failed_splits = 0, merges = 0;
  std::size_t arrangement_edges = 0;
  double min_area = 0;   // the smallest area a cell may be split at (derived or given)
  double min_width = 0;  // the smallest mean width a cell may be split at

  bool operator==(const SegmentationStats&) const = default;
};

struct Segmentation {
  FieldScale scale;  // as resolved; points' a, b, c, d, δ and cells' scalars are in its units
  DegenerateSearch degenerate;
  TensorlineParams tensorline;  // as used (defaults derived from the mesh)
  int duplicate_separatrices = 0, joined_separatrices = 0;
  std::vector<SegLine> lines;  // boundary loops, separatrices, refinement lines
  std::vector<Chain> chains;
  std::vector<Cell> cells;
  SegmentationStats stats;

  bool operator==(const Segmentation&) const = default;
};

// Throws InputError on impossible parameters.
// `progress`, when given, is told what the stage is doing ("tracing separatrices", "split
// round 3: 412 cells", ...), for a terminal display; it never changes the result.
using SegmentationProgress = std::function<void(const std::string&)>;
Segmentation segment_field(const TensorField2& field, const SegmentationParams& params = {},
                           const SegmentationProgress& progress = {});

// The cell's outer boundary as a closed polygon (counter-clockwise, last point ≠ first).
std::vector<Vec2> cell_polygon(const Segmentation& s, const Cell& c);
std::vector<Vec2> chain_loop_polygon(const Segmentation& s, const std::vector<ChainUse>& loop);

}  // namespace tl
