#include "figure/figure_layout.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "figure/text_metrics.h"
#include "figure/ticks.h"

namespace tl {
namespace {

const Rgb kInk{0, 0, 0};
const Rgb kGrey{0.3, 0.3, 0.3};

// One annotation: its size, and how to draw it with its top-left corner at a point.
struct Block {
  double width = 0, height = 0;
  std::function<void(FigPoint, FigGroup&)> emit;
  std::string id;
};

FigPath rectangle(FigPoint a, double w, double h, FigStroke stroke, std::optional<Rgb> fill) {
  return FigPath{{a, {a.x + w, a.y}, {a.x + w, a.y + h}, {a.x, a.y + h}}, true, stroke, fill};
}

FigPath segment(FigPoint a, FigPoint b, FigStroke stroke) {
  return FigPath{{a, b}, false, stroke, std::nullopt};
}

std::vector<std::pair<double, Rgb>> gradient_stops(ColorMap map) {
  std::vector<std::pair<double, Rgb>> stops;
  constexpr int kStops = 32;  // the maps are smooth: 32 linear pieces are within a shade
  for (int i = 0; i <= kStops; ++i) {
    const double x = static_cast<double>(i) / kStops;
    stops.emplace_back(x, evaluate(map, x));
  }
  return stops;
}

// The ticks of a bar `length` points long: about five, fewer where their labels would touch —
// side by side (a horizontal bar) a label's width and half an em of air between neighbours,
// stacked (vertical) one and a half lines. Fills `labels` and the widest label's width.
Ticks fitting_ticks(const ColorBarSpec& bar, double font, double length, bool vertical,
                    std::vector<std::string>& labels, double& widest) {
  const double span = bar.hi > bar.lo ? bar.hi - bar.lo : 1;
  for (int target = 5;; --target) {
    const Ticks ticks = nice_ticks(bar.lo, bar.hi, target);
    labels.clear();
    widest = 0;
    for (double v : ticks.values) {
      labels.push_back(tick_label(v, ticks));
      widest = std::max(widest, text_width_pt(labels.back(), font));
    }
    const double room = length * ticks.step / span;  // between neighbouring ticks
    const double needed = vertical ? 1.5 * font : widest + 0.5 * font;
    if (room >= needed || target <= 2 || ticks.values.size() <= 2) return ticks;
  }
}

Block color_bar_block(const ColorBarSpec& bar, double font, double length, bool vertical,
                      int index) {
  std::vector<std::string> labels;
  double widest = 0;
  const Ticks ticks = fitting_ticks(bar, font, length, vertical, labels, widest);
  const double thickness = font, tick = 0.3 * font, title_h = 1.4 * font;
  const double hair = 0.05 * font;  // tick and outline strokes (0.4 pt at 8 pt)
  const double top = vertical ? title_h + 0.5 * font : title_h;  // room for the top label
  const double ascent = text_ascent_pt(font);
  const double title_w = text_width_pt(bar.title, font);
  Block b;
  b.id = fmt::format("color-bar-{}", index + 1);
  if (vertical) {
    b.width = std::max(title_w, thickness + tick + 0.3 * font + widest);
    b.height = top + length + 0.5 * font;
  } else {
    b.width = std::max(title_w, length + widest);
    b.height = title_h + thickness + tick + 0.3 * font + ascent;
  }
  b.emit = [=](FigPoint at, FigGroup& g) {
    g.items.push_back(FigText{{at.x, at.y + font}, bar.title, font, TextAlign::kLeft, kInk});
    const double span = bar.hi > bar.lo ? bar.hi - bar.lo : 1;
    // The bar's origin and its direction of increasing value.
    const FigPoint bar_at{vertical ? at.x : at.x + 0.5 * widest, at.y + top};
    const double w = vertical ? thickness : length, h = vertical ? length : thickness;
    g.items.push_back(FigGradient{bar_at, w, h, vertical, gradient_stops(bar.map)});
    g.items.push_back(rectangle(bar_at, w, h, {kGrey, hair}, std::nullopt));
    const auto place = [&](double v) {  // the point on the bar's tick side where v sits
      const double f = (v - bar.lo) / span;
      return vertical ? FigPoint{bar_at.x + w, bar_at.y + h - f * h}
                      : FigPoint{bar_at.x + f * w, bar_at.y + h};
    };
    for (std::size_t i = 0; i < ticks.values.size(); ++i) {
      const FigPoint p = place(ticks.values[i]);
      if (vertical) {
        g.items.push_back(segment(p, {p.x + tick, p.y}, {kInk, hair}));
        g.items.push_back(FigText{
            {p.x + tick + 0.3 * font, p.y + 0.35 * font}, labels[i], font, TextAlign::kLeft, kInk});
      } else {
        g.items.push_back(segment(p, {p.x, p.y + tick}, {kInk, hair}));
        g.items.push_back(FigText{
            {p.x, p.y + tick + 0.3 * font + ascent}, labels[i], font, TextAlign::kCentre, kInk});
      }
    }
    if (bar.lo < 0 && bar.hi > 0) {  // zero stress: a line across the bar
      const FigPoint p = place(0);
      g.items.push_back(vertical ? segment({bar_at.x, p.y}, p, {kInk, 2 * hair})
                                 : segment({p.x, bar_at.y}, p, {kInk, 2 * hair}));
    }
  };
  return b;
}

Block legend_block(const std::vector<LegendEntry>& entries, const std::string& title, double font) {
  const double row = 1.5 * font, symbol = 2 * font;
  double widest = text_width_pt(title, font);
  for (const LegendEntry& e : entries)
    widest = std::max(widest, symbol + 0.5 * font + text_width_pt(e.label, font));
  Block b;
  b.id = "topology-legend";
  b.width = widest;
  b.height = 1.4 * font + row * static_cast<double>(entries.size());
  b.emit = [=](FigPoint at, FigGroup& g) {
    g.items.push_back(FigText{{at.x, at.y + font}, title, font, TextAlign::kLeft, kInk});
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const LegendEntry& e = entries[i];
      const double y = at.y + 1.4 * font + row * (static_cast<double>(i) + 0.5);
      const FigPoint mid{at.x + symbol / 2, y};
      switch (e.symbol) {
        case LegendSymbol::kLine:
          g.items.push_back(segment({at.x, y}, {at.x + symbol, y},
                                    {e.color, 0.3 * font, e.dashed ? 0.4 * font : 0}));
          break;
        case LegendSymbol::kDisc:
          g.items.push_back(FigCircle{mid, 0.45 * font, {kInk, 0.05 * font}, e.color});
          break;
        case LegendSymbol::kRing:
          g.items.push_back(FigCircle{mid, 0.45 * font, {e.color, 0.15 * font}, std::nullopt});
          break;
        case LegendSymbol::kDot:
          g.items.push_back(FigCircle{mid, 0.18 * font, {}, e.color});
          break;
      }
      g.items.push_back(FigText{
          {at.x + symbol + 0.5 * font, y + 0.35 * font}, e.label, font, TextAlign::kLeft, kInk});
    }
  };
  return b;
}

Block glyph_legend_block(const GlyphLegendSpec& spec, double font) {
  double symbol = 2 * font, height = 1.4 * font;
  for (const GlyphSample& g : spec.samples) symbol = std::max(symbol, 2 * g.major_pt);
  double widest = text_width_pt("glyphs", font);
  std::vector<double> rows;
  for (const GlyphSample& g : spec.samples) {
    rows.push_back(std::max(1.5 * font, 2 * g.minor_pt + 0.5 * font));
    height += rows.back();
    widest = std::max(widest, symbol + 0.5 * font + text_width_pt(g.label, font));
  }
  if (!spec.note.empty()) {
    height += 1.5 * font;
    widest = std::max(widest, text_width_pt(spec.note, font));
  }
  Block b;
  b.id = "glyph-legend";
  b.width = widest;
  b.height = height;
  b.emit = [=](FigPoint at, FigGroup& g) {
    g.items.push_back(FigText{{at.x, at.y + font}, "glyphs", font, TextAlign::kLeft, kInk});
    double y = at.y + 1.4 * font;
    for (std::size_t i = 0; i < spec.samples.size(); ++i) {
      const GlyphSample& s = spec.samples[i];
      const FigPoint c{at.x + symbol / 2, y + rows[i] / 2};
      FigPath ellipse{{}, true, {kInk, 0.05 * font}, Rgb{0.75, 0.8, 0.9}};
      constexpr int kSides = 48;
      for (int k = 0; k < kSides; ++k) {
        const double t = 2 * M_PI * k / kSides;
        ellipse.points.push_back({c.x + s.major_pt * std::cos(t), c.y + s.minor_pt * std::sin(t)});
      }
      g.items.push_back(std::move(ellipse));
      g.items.push_back(FigText{
          {at.x + symbol + 0.5 * font, c.y + 0.35 * font}, s.label, font, TextAlign::kLeft, kInk});
      y += rows[i];
    }
    if (!spec.note.empty())
      g.items.push_back(FigText{{at.x, y + 1.1 * font}, spec.note, font, TextAlign::kLeft, kInk});
  };
  return b;
}

std::string length_label(double length, const std::string& unit) {
  Ticks t;
  t.step = length;
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(length) + 1e-9)));
  const std::string number = tick_label(length, t);
  return unit.empty() ? number : number + " " + unit;
}

// At most a quarter of the render's width and at most `most_pt` long.
Block scale_bar_block(const ScaleBarSpec& s, const FigureContent& c, double font, double most_pt) {
  const double pt_per_world = 72.0 / c.dpi / s.world_per_pixel;
  const double length =
      scale_bar_length(std::min(0.25 * c.image_width * s.world_per_pixel, most_pt / pt_per_world));
  const double bar = length / s.world_per_pixel * 72.0 / c.dpi;  // points
  const std::string label = length_label(length, s.unit);
  Block b;
  b.id = "scale-bar";
  b.width = std::max(bar, text_width_pt(label, font));
  b.height = 1.4 * font + 0.4 * font;
  b.emit = [=](FigPoint at, FigGroup& g) {
    g.items.push_back(
        FigText{{at.x + bar / 2, at.y + font}, label, font, TextAlign::kCentre, kInk});
    g.items.push_back(rectangle({at.x, at.y + 1.4 * font}, bar, 0.4 * font, {}, kInk));
  };
  return b;
}

// Moves the overlay's points from render pixels onto the page.
void place_overlay(FigGroup& g, FigPoint origin, double scale) {
  const auto move = [&](FigPoint& p) { p = {origin.x + p.x * scale, origin.y + p.y * scale}; };
  for (FigItem& item : g.items) {
    if (auto* p = std::get_if<FigPath>(&item))
      for (FigPoint& q : p->points) move(q);
    else if (auto* c = std::get_if<FigCircle>(&item))
      move(c->centre);
    else if (auto* t = std::get_if<FigText>(&item))
      move(t->at);
    else if (auto* gr = std::get_if<FigGradient>(&item))
      move(gr->top_left);
  }
  for (FigGroup& child : g.children) place_overlay(child, origin, scale);
}

double whole_pixels(double points, double dpi) {
  return std::ceil(points * dpi / 72.0 - 1e-9) * 72.0 / dpi;
}

}  // namespace

double scale_bar_length(double most) {
  const double power = std::pow(10.0, std::floor(std::log10(most)));
  const double f = most / power;
  return (f >= 5 ? 5 : f >= 2 ? 2 : 1) * power;
}

FigureDoc layout_figure(const FigureContent& c, const std::optional<AnnotationsDesc>& a) {
  FigureDoc doc;
  doc.dpi = c.dpi;
  doc.title = c.title;
  doc.image_width = c.image_width, doc.image_height = c.image_height;
  const double scale = 72.0 / c.dpi;
  const double image_w = c.image_width * scale, image_h = c.image_height * scale;
  doc.width = image_w, doc.height = image_h;

  FigGroup overlay{"topology", true, {}, c.overlay};
  place_overlay(overlay, doc.image_at, scale);
  if (!overlay.children.empty()) doc.groups.push_back(std::move(overlay));
  if (!a) return doc;

  const double font = a->font_pt;
  const bool row = a->placement == AnnotationPlacement::kMarginBottom;
  std::vector<Block> blocks;
  if (a->color_bars)
    for (std::size_t i = 0; i < c.color_bars.size(); ++i) {
      const double length =
          row ? std::clamp(0.3 * image_w, 8 * font, 30 * font)
              : std::clamp((is_margin(a->placement) ? 0.4 : 0.25) * image_h, 6 * font, 24 * font);
      blocks.push_back(color_bar_block(c.color_bars[i], font, length, !row, static_cast<int>(i)));
    }
  if (a->topology_legend && !c.topology_legend.empty())
    blocks.push_back(legend_block(c.topology_legend, c.legend_title, font));
  if (a->glyph_legend && c.glyph_legend)
    blocks.push_back(glyph_legend_block(*c.glyph_legend, font));
  if (c.scale_bar) {  // in a column, no wider than the other blocks (or 6 em)
    double most = row ? 0.25 * image_w : 6 * font;
    for (const Block& b : blocks)
      if (!row) most = std::max(most, b.width);
    blocks.push_back(scale_bar_block(*c.scale_bar, c, font, most));
  }
  if (blocks.empty()) return doc;

  // The blocks' extent in their column or row.
  const double gap = font;
  double along = 0, across = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    along += (i ? (row ? 2 : 1.2) * gap : 0) + (row ? blocks[i].width : blocks[i].height);
    across = std::max(across, row ? blocks[i].height : blocks[i].width);
  }
  FigPoint start;
  FigGroup legends{"annotations", false, {}, {}};
  switch (a->placement) {
    case AnnotationPlacement::kMarginRight:
      doc.width = whole_pixels(image_w + 2 * gap + across, c.dpi);
      doc.height = whole_pixels(std::max(image_h, along + 2 * gap), c.dpi);
      start = {image_w + gap, gap};
      break;
    case AnnotationPlacement::kMarginBottom:
      doc.width = whole_pixels(std::max(image_w, along + 2 * gap), c.dpi);
      doc.height = whole_pixels(image_h + 2 * gap + across, c.dpi);
      start = {gap, image_h + gap};
      break;
    default: {  // inside a corner, on a box
      const bool right = a->placement == AnnotationPlacement::kInsideTopRight ||
                         a->placement == AnnotationPlacement::kInsideBottomRight;
      const bool bottom = a->placement == AnnotationPlacement::kInsideBottomLeft ||
                          a->placement == AnnotationPlacement::kInsideBottomRight;
      const double box_w = across + 2 * gap, box_h = along + 2 * gap;
      const FigPoint box{right ? image_w - gap - box_w : gap, bottom ? image_h - gap - box_h : gap};
      legends.items.push_back(rectangle(box, box_w, box_h, {kGrey, 0.05 * font}, Rgb{1, 1, 1}));
      start = {box.x + gap, box.y + gap};
    }
  }
  double offset = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    FigGroup g{blocks[i].id, false, {}, {}};
    blocks[i].emit(row ? FigPoint{start.x + offset, start.y} : FigPoint{start.x, start.y + offset},
                   g);
    legends.children.push_back(std::move(g));
    offset += (row ? blocks[i].width : blocks[i].height) + (row ? 2 : 1.2) * gap;
  }
  doc.groups.push_back(std::move(legends));
  return doc;
}

}  // namespace tl
