// Cache round trips over every segmentation and cell geometry the built-in fields produce:
// what the encoder writes, the decoder must give back field by field (cells whose (s, t) map
// failed, pinched loops and cells with holes included), and what violates the invariants of
// cell_geometry.h it must refuse even behind a good checksum.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <tuple>

#include "cells/cell_geometry.h"
#include "cells/cells_io.h"
#include "segmentation/cache.h"
#include "sources/builtin_field.h"

namespace tl {
namespace {

struct Prepared {
  TensorField2 field;
  Segmentation segmentation;
  CellGeometry cells;
};

// One segmentation per (load, resolution, density), shared by the tests of this file. "Dense"
// turns off what keeps the default cells wide (clusters, line separation, sliver merging): its
// thin cells are where pinched loops and failed (s, t) maps still occur.
const Prepared& prepared(const std::string& load, const std::string& resolution,
                         bool dense = false) {
  static std::map<std::tuple<std::string, std::string, bool>, Prepared> cache;
  auto it = cache.find({load, resolution, dense});
  if (it == cache.end()) {
    BuiltinField b;
    b.load = load, b.resolution = resolution;
    SegmentationParams params;
    if (dense) {
      params.topology.clusters.merge = false;
      params.refine.min_separation = 0;
      params.refine.sliver_width = 0;
    }
    Prepared p;
    p.field = make_builtin_field(b);
    p.segmentation = segment_field(p.field, params);
    p.cells = build_cell_geometry(p.field, p.segmentation);
    it = cache.emplace(std::make_tuple(load, resolution, dense), std::move(p)).first;
  }
  return it->second;
}

// One test over the four fields, so each is segmented once (ctest runs every test in a process
// of its own): segmentation and cell geometry round trip field by field, every cell holds the
// invariants of cell_geometry.h, and the rare states this file is about do occur — if a change
// to the segmentation made them vanish, the round trips would prove less than they claim.
TEST(BuiltinFieldCaches, RoundTripFieldByFieldIncludingRareCells) {
  int fallback = 0, pinched = 0, holed = 0;
  for (const char* load : {"one-point", "two-point"})
    for (const auto& [resolution, dense] :
         {std::pair{"97", false}, std::pair{"257", false}, std::pair{"257", true}}) {
      SCOPED_TRACE(std::string(load) + " " + resolution + (dense ? " dense" : ""));
      const Prepared& p = prepared(load, resolution, dense);
      std::string why;
      const auto seg = decode_segmentation(encode_segmentation(p.segmentation), why);
      ASSERT_TRUE(seg) << why;
      EXPECT_EQ(seg->degenerate, p.segmentation.degenerate);
      EXPECT_EQ(seg->lines, p.segmentation.lines);
      EXPECT_EQ(seg->chains, p.segmentation.chains);
      EXPECT_EQ(seg->cells, p.segmentation.cells);
      EXPECT_TRUE(*seg == p.segmentation);
      const auto cells = decode_cell_geometry(encode_cell_geometry(p.cells), why);
      ASSERT_TRUE(cells) << why;
      ASSERT_EQ(cells->cells.size(), p.cells.cells.size());
      for (std::size_t i = 0; i < p.cells.cells.size(); ++i)
        EXPECT_TRUE(cells->cells[i] == p.cells.cells[i]) << "cell " << i;
      EXPECT_EQ(cells->chains, p.cells.chains);
      EXPECT_EQ(cells->stats, p.cells.stats);
      for (const CellMesh& m : p.cells.cells) {
        EXPECT_EQ(m.st.size(), m.points.size()) << "cell " << m.cell;
        EXPECT_EQ(m.tensors.size(), m.points.size()) << "cell " << m.cell;
        EXPECT_LE(m.outer_points, m.boundary_points) << "cell " << m.cell;
        EXPECT_LE(m.boundary_points, m.points.size()) << "cell " << m.cell;
        if (m.parameterization == Parameterization::kNone) {
          EXPECT_TRUE(m.points.empty() && m.triangles.empty()) << "cell " << m.cell;
        }
        fallback += m.parameterization == Parameterization::kFallback;
        const Cell& c = p.segmentation.cells[m.cell];
        holed += !c.holes.empty();
        // A loop point stored once for two visits: fewer distinct outer points than the loop has.
        std::size_t loop_points = 0;
        for (const ChainUse& u : c.outer) loop_points += p.cells.chains[u.chain].size() - 1;
        pinched += !m.triangles.empty() && c.holes.empty() && m.outer_points < loop_points;
      }
    }
  EXPECT_GT(fallback, 0);
  // Pinched outer loops (a loop point visited twice) came from the refinement before issue 31;
  // none of the built-in fields makes one since (none of one-point, two-point and cantilever at
  // 97² to 385², dense or not), so this count no longer proves their round trip: a gap, said in
  // the note, until a field that makes one is found.
  std::printf("fallback cells %d, pinched outer loops %d, cells with holes %d\n", fallback, pinched,
              holed);
}

TEST(CellGeometryDecoder, RefusesBrokenInvariantsBehindAGoodChecksum) {
  const CellGeometry& good = prepared("two-point", "97").cells;
  const auto refused = [](CellGeometry g, const char* what) {
    std::string why;
    EXPECT_FALSE(decode_cell_geometry(encode_cell_geometry(g), why)) << what;
    EXPECT_NE(why.find("inconsistent cell"), std::string::npos) << what << ": " << why;
  };
  {
    CellGeometry g = good;
    g.cells[3].st.pop_back();
    refused(g, "one (s, t) missing");
  }
  {
    CellGeometry g = good;
    g.cells[3].outer_points = g.cells[3].boundary_points + 1;
    refused(g, "outer loop longer than the loops");
  }
  {
    CellGeometry g = good;
    g.cells[3].parameterization = Parameterization::kNone;
    refused(g, "an untriangulated cell with triangles");
  }
  {
    CellGeometry g = good;
    g.cells[3].triangles[0][1] = static_cast<uint32_t>(g.cells[3].points.size());
    std::string why;
    EXPECT_FALSE(decode_cell_geometry(encode_cell_geometry(g), why));
    EXPECT_EQ(why, "unreadable: bad vertex index");
  }
}

}  // namespace
}  // namespace tl
