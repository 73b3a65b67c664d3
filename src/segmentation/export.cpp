#include "segmentation/export.h"

#include "core/atomic_file.h"
#include "segmentation/params_json.h"
#include "sources/vtu_builder.h"

namespace tl {
namespace {

nlohmann::json points_json(const std::vector<Vec2>& pts) {
  nlohmann::json a = nlohmann::json::array();
  for (const Vec2& p : pts) a.push_back({p.x, p.y});
  return a;
}

}  // namespace

nlohmann::json quality_json(const SegmentationQuality& q) {
  const auto alignment = [](const LineAlignment& a) {
    return nlohmann::json{{"lines", a.lines},
                          {"length", a.length},
                          {"length_near_points", a.length_near_points},
                          {"p50_degrees", a.p50_degrees},
                          {"p99_degrees", a.p99_degrees},
                          {"max_degrees", a.max_degrees},
                          {"length_above_2_degrees", a.length_above_2_degrees}};
  };
  const CellWidths& w = q.widths;
  return {{"alignment",
           {{"separatrices", alignment(q.separatrices)},
            {"refinement", alignment(q.refinement)},
            {"all", alignment(q.all)}}},
          {"longest_line_points", q.longest_line_points},
          {"widths",
           {{"domain_width", w.domain_width},
            {"narrow_fraction", w.narrow_fraction},
            {"cells", w.cells},
            {"narrow", w.narrow},
            {"free_cells", w.free_cells},
            {"narrow_free", w.narrow_free},
            {"p10", w.p10},
            {"p50", w.p50},
            {"p90", w.p90},
            {"min", w.min}}}};
}

nlohmann::json segmentation_report(const Segmentation& s, const SegmentationParams& params,
                                   const SegmentationQuality* quality) {
  nlohmann::json j;
  j["degenerate_points"] = nlohmann::json::array();
  int wedges = 0, trisectors = 0, centres = 0, unstable = 0, other_structures = 0;
  for (const DegeneratePoint& p : s.degenerate.points) {
    nlohmann::json rays = nlohmann::json::array();
    for (const DegenerateRay& r : p.rays)
      rays.push_back({{"angle", r.angle},
                      {"field", to_string(r.field)},
                      {"separatrix", r.separatrix},
                      {"spoke", r.spoke}});
    j["degenerate_points"].push_back({{"x", p.position.x},
                                      {"y", p.position.y},
                                      {"type", to_string(p.type)},
                                      {"index", 0.5 * p.index2},
                                      {"delta", p.delta},
                                      {"radius", p.radius},
                                      {"members", points_json(p.members)},
                                      {"separatrices", rays}});
    (p.type == DegenerateType::kWedge       ? wedges
     : p.type == DegenerateType::kTrisector ? trisectors
     : p.type == DegenerateType::kCentre    ? centres
     : p.type == DegenerateType::kUnstable  ? unstable
                                            : other_structures) += 1;
  }
  j["degenerate_elements"] = nlohmann::json::array();
  for (const DegenerateElement& e : s.degenerate.elements)
    j["degenerate_elements"].push_back(
        {{"kind", e.kind == DegenerateElement::Kind::kEdge ? "edge" : "triangle"},
         {"vertices", e.kind == DegenerateElement::Kind::kEdge
                          ? nlohmann::json{e.vertices[0], e.vertices[1]}
                          : nlohmann::json{e.vertices[0], e.vertices[1], e.vertices[2]}}});
  nlohmann::json separatrix_stops = nlohmann::json::object();  // why each separatrix ended
  for (const SegLine& l : s.lines)
    if (l.origin == LineOrigin::kSeparatrix) {
      auto& n = separatrix_stops[to_string(l.stop)];
      n = n.is_null() ? 1 : n.get<int>() + 1;
    }
  j["separatrices"] = nlohmann::json::array();
  j["refinement_lines"] = nlohmann::json::array();
  for (const SegLine& l : s.lines) {
    if (l.origin == LineOrigin::kBoundary) continue;
    nlohmann::json o = {{"field", to_string(l.field)},
                        {"points", points_json(l.points)},
                        {"stop", to_string(l.stop)}};
    if (l.origin == LineOrigin::kSeparatrix) {
      o["from"] = l.from;
      j["separatrices"].push_back(o);
    } else {
      j["refinement_lines"].push_back(o);
    }
  }
  j["cells"] = nlohmann::json::array();
  int counts[4] = {0, 0, 0, 0};
  for (const Cell& c : s.cells) {
    nlohmann::json sides = nlohmann::json::array();
    for (const CellSide& side : c.sides)
      sides.push_back({{"field", to_string(side.kind)}, {"points", points_json(side.points)}});
    nlohmann::json holes = nlohmann::json::array();
    for (const auto& h : c.holes) holes.push_back(points_json(chain_loop_polygon(s, h)));
    j["cells"].push_back({{"id", c.id},
                          {"class", to_string(c.cls)},
                          {"sides", sides},
                          {"holes", holes},
                          {"area", c.area},
                          {"hanging_nodes", points_json(c.hanging_nodes)},
                          {"degenerate_points", c.degenerate_points}});
    counts[static_cast<int>(c.cls)] += 1;
  }
  j["counts"] = {{"wedges", wedges},
                 {"trisectors", trisectors},
                 {"centres", centres},
                 {"unstable", unstable},
                 {"cancelled_or_higher_order", other_structures},
                 {"separatrix_stops", separatrix_stops},
                 {"separatrices", j["separatrices"].size()},
                 {"refinement_lines", j["refinement_lines"].size()},
                 {"cells", s.cells.size()},
                 {"quad", counts[0]},
                 {"boundary", counts[1]},
                 {"degenerate", counts[2]},
                 {"other", counts[3]}};
  j["timings"] = {
      {"topology_s", s.stats.seconds_topology}, {"arrangement_s", s.stats.seconds_arrangement},
      {"refine_s", s.stats.seconds_refine},     {"total_s", s.stats.seconds_total},
      {"split_rounds", s.stats.split_rounds},   {"splits", s.stats.splits},
      {"failed_splits", s.stats.failed_splits}, {"merges", s.stats.merges}};
  if (quality) j["quality"] = quality_json(*quality);
  j["parameters"] = to_json(params);
  j["field_scale"] = {{"lambda_ref", s.scale.lambda_ref},
                      {"relative_shear_constant", s.scale.relative_shear_constant},
                      {"lambda_ref_auto", s.scale.lambda_ref_auto},
                      {"relative_shear_auto", s.scale.relative_shear_auto}};
  return j;
}

void write_segmentation_vtu(const Segmentation& s, const std::string& path) {
  VtuBuilder b;
  std::vector<double> kind, id, cls, field, area;
  const auto add_points = [&](const std::vector<Vec2>& pts) {
    std::vector<int64_t> ids;
    for (const Vec2& p : pts) {
      ids.push_back(static_cast<int64_t>(b.points.size() / 3));
      b.points.insert(b.points.end(), {p.x, p.y, 0.0});
    }
    return ids;
  };
  for (const Cell& c : s.cells) {
    b.add_cell(VtuBuilder::kPolygon, add_points(cell_polygon(s, c)));
    kind.push_back(0), id.push_back(c.id), cls.push_back(static_cast<double>(c.cls)),
        field.push_back(-1), area.push_back(c.area);
  }
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    const SegLine& l = s.lines[i];
    b.add_cell(VtuBuilder::kPolyLine, add_points(l.points));
    kind.push_back(l.origin == LineOrigin::kBoundary     ? 1
                   : l.origin == LineOrigin::kSeparatrix ? 2
                                                         : 3);
    id.push_back(static_cast<double>(i)), cls.push_back(-1);
    field.push_back(l.origin == LineOrigin::kBoundary ? -1 : static_cast<double>(l.field)),
        area.push_back(0);
  }
  for (std::size_t i = 0; i < s.degenerate.points.size(); ++i) {
    b.add_cell(VtuBuilder::kVertex, add_points({s.degenerate.points[i].position}));
    kind.push_back(4), id.push_back(static_cast<double>(i)),
        cls.push_back(static_cast<double>(s.degenerate.points[i].type));
    field.push_back(-1), area.push_back(0);
  }
  b.cell_array("kind", 1, kind);
  b.cell_array("id", 1, id);
  b.cell_array("class", 1, cls);
  b.cell_array("field", 1, field);
  b.cell_array("area", 1, area);
  b.write(path, "tensorloom segmentation");
}

}  // namespace tl
