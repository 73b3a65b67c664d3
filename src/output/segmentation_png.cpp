#include "output/segmentation_png.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "field/geometry2.h"
#include "output/rgb_image.h"
#include "shading/color.h"
#include "shading/debug_layer.h"

namespace tl {
namespace {

using CanvasRgb = std::array<float, 3>;  // linear, as shading's colours

class Canvas {
 public:
  Canvas(int w, int h, Vec2 lo, double scale)
      : w_(w),
        h_(h),
        lo_(lo),
        scale_(scale),
        px_(static_cast<std::size_t>(w) * h, CanvasRgb{1, 1, 1}) {}

  Vec2 to_pixel(Vec2 p) const { return {(p.x - lo_.x) * scale_, h_ - (p.y - lo_.y) * scale_}; }

  // Even-odd scanline fill of several loops (outer boundary and holes).
  void fill(const std::vector<std::vector<Vec2>>& loops, CanvasRgb c) {
    std::vector<std::vector<Vec2>> px;
    double ymin = 1e300, ymax = -1e300;
    for (const auto& l : loops) {
      std::vector<Vec2> q;
      for (const Vec2& p : l)
        q.push_back(to_pixel(p)), ymin = std::min(ymin, q.back().y),
                                  ymax = std::max(ymax, q.back().y);
      px.push_back(std::move(q));
    }
    for (int y = std::max(0, static_cast<int>(ymin));
         y <= std::min(h_ - 1, static_cast<int>(ymax) + 1); ++y) {
      const double yc = y + 0.5;
      std::vector<double> xs;
      for (const auto& poly : px)
        for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
          if ((poly[i].y > yc) != (poly[j].y > yc))
            xs.push_back(poly[i].x +
                         (yc - poly[i].y) * (poly[j].x - poly[i].x) / (poly[j].y - poly[i].y));
      std::sort(xs.begin(), xs.end());
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2)
        for (int x = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
             x <= std::min(w_ - 1, static_cast<int>(std::floor(xs[k + 1] - 0.5))); ++x)
          at(x, y) = c;
    }
  }

  void disc(Vec2 centre, double radius, CanvasRgb c) {
    const Vec2 q = to_pixel(centre);
    for (int y = static_cast<int>(q.y - radius - 1); y <= static_cast<int>(q.y + radius + 1); ++y)
      for (int x = static_cast<int>(q.x - radius - 1); x <= static_cast<int>(q.x + radius + 1); ++x)
        if (x >= 0 && y >= 0 && x < w_ && y < h_ &&
            std::hypot(x + 0.5 - q.x, y + 0.5 - q.y) <= radius)
          at(x, y) = c;
  }

  void polyline(const std::vector<Vec2>& pts, double width, CanvasRgb c) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec2 a = to_pixel(pts[i]), b = to_pixel(pts[i + 1]);
      const int steps = std::max(1, static_cast<int>(length(b - a) * 2));
      for (int k = 0; k <= steps; ++k) {
        const Vec2 p = a + (static_cast<double>(k) / steps) * (b - a);
        for (int y = static_cast<int>(p.y - width); y <= static_cast<int>(p.y + width); ++y)
          for (int x = static_cast<int>(p.x - width); x <= static_cast<int>(p.x + width); ++x)
            if (x >= 0 && y >= 0 && x < w_ && y < h_ &&
                std::hypot(x + 0.5 - p.x, y + 0.5 - p.y) <= 0.5 * width)
              at(x, y) = c;
      }
    }
  }

  const std::vector<CanvasRgb>& pixels() const { return px_; }

 private:
  int w_, h_;
  Vec2 lo_;
  double scale_;
  std::vector<CanvasRgb> px_;
  CanvasRgb& at(int x, int y) { return px_[static_cast<std::size_t>(y) * w_ + x]; }
};

// A light tint of the class colour (shading's palette), varied per cell so that neighbours
// differ.
CanvasRgb class_colour(CellClass c, uint32_t id) {
  const float v = 0.06f * static_cast<float>((id * 2654435761u >> 28) & 3);
  const tl::Rgb base = cell_class_color(c);
  const auto tint = [&](double channel) { return static_cast<float>(0.7 + 0.3 * channel) - v; };
  return {tint(base.r), tint(base.g), tint(base.b)};
}

// How a line is drawn (width in pixels of a 512 px picture) and in which pass.
struct LineStyle {
  int pass;
  double width;
  CanvasRgb colour;
};

LineStyle line_style(const SegLine& l) {
  const bool major = l.field == EigenField::kMajor;
  switch (l.origin) {
    case LineOrigin::kRefinement:
      return {0, 1.0, major ? CanvasRgb{0.95f, 0.45f, 0.45f} : CanvasRgb{0.45f, 0.55f, 0.95f}};
    case LineOrigin::kSeparatrix:
      return {1, 2.5, major ? CanvasRgb{0.8f, 0.0f, 0.0f} : CanvasRgb{0.0f, 0.15f, 0.8f}};
    case LineOrigin::kBoundary:
      break;
  }
  return {1, 2.0, {0, 0, 0}};
}

}  // namespace

void write_segmentation_png(const Segmentation& s, const std::string& path, int size) {
  Box2 box;
  for (const SegLine& l : s.lines)
    if (l.origin == LineOrigin::kBoundary)
      for (const Vec2& p : l.points) box.add(p);
  Vec2 lo = box.lo;
  const Vec2 hi = box.hi;
  const double extent = box.longer_side();
  const double margin = 0.03 * extent;
  lo = {lo.x - margin, lo.y - margin};
  const double scale = size / (extent + 2 * margin);
  const int w = std::max(1, static_cast<int>(std::ceil((hi.x - lo.x + margin) * scale)));
  const int h = std::max(1, static_cast<int>(std::ceil((hi.y - lo.y + margin) * scale)));
  Canvas canvas(w, h, lo, scale);
  const double px = size / 512.0;  // line widths scale with the picture
  for (const Cell& c : s.cells) {
    std::vector<std::vector<Vec2>> loops = {cell_polygon(s, c)};
    for (const auto& hole : c.holes) loops.push_back(chain_loop_polygon(s, hole));
    canvas.fill(loops, class_colour(c.cls, c.id));
  }
  for (int pass : {0, 1})  // refinement lines first, under the separatrices and the boundary
    for (const Chain& ch : s.chains) {
      const LineStyle style = line_style(s.lines[ch.line]);
      if (style.pass == pass) canvas.polyline(ch.points, style.width * px, style.colour);
    }
  for (const DegeneratePoint& d : s.degenerate.points) {
    // Black disc: wedge; white in black: trisector; a ring: a centre (index +1); grey: index 0.
    if (d.type == DegenerateType::kCentre) {
      canvas.disc(d.position, 8 * px, {0, 0, 0});
      canvas.disc(d.position, 5 * px, {1, 1, 1});
      canvas.disc(d.position, 3 * px, {0, 0, 0});
      continue;
    }
    canvas.disc(d.position, 5 * px,
                d.index2 == 0 ? CanvasRgb{0.5f, 0.5f, 0.5f} : CanvasRgb{0, 0, 0});
    if (d.type == DegenerateType::kTrisector) canvas.disc(d.position, 3 * px, {1, 1, 1});
  }

  std::vector<unsigned char> bytes(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t i = 0; i < canvas.pixels().size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double v = std::clamp(canvas.pixels()[i][k], 0.0f, 1.0f);
      bytes[3 * i + k] = static_cast<unsigned char>(std::lround(255 * linear_to_srgb(v)));
    }
  write_rgb_image(path, w, h, bytes);
}

}  // namespace tl
