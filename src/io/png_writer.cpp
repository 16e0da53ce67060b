// PNG picture of a mesh through cairo: the SVG writer's drawing (quads
// coloured by scaled Jacobian, leader and boundary edges on top, optionally
// coloured per tag with a legend of names, optional node numbers, a colour bar
// and a one-line title of counts), rendered at 1.5 pixels per SVG unit.
//
// Quads are filled in 256 colour levels, one path per level, so a dense mesh
// costs a few hundred fills instead of one per quad. Up to 20,000 quads (the
// SVG's threshold) quad edges are stroked thinly; beyond that there are no
// quad strokes and fills are not antialiased, so neighbouring quads leave no
// background seams (the antialiased boundary lines hide the stair steps).
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <ostream>
#include <string>
#include <vector>

#include "io/picture_labels.hpp"
#include "io/picture_layout.hpp"
#include "quadsplit/errors.hpp"
#include "quadsplit/io.hpp"
#include "quadsplit/quality.hpp"

namespace quadsplit {
namespace {

constexpr double margin = detail::PictureLayout::margin;
constexpr double title_height = detail::PictureLayout::title_height;
constexpr double legend_height = detail::kLegendHeight;
constexpr double pixels_per_unit = 1.5;
constexpr std::size_t max_stroked_quads = detail::kMaxStrokedQuads;
constexpr int colour_levels = 256;

using detail::Rgb;
constexpr const auto& stops = detail::kQualityStops;

// The shared colour map, components scaled to cairo's 0..1.
Rgb colour_at(double t) {
  const Rgb c = detail::quality_colour(t);
  return {c.r / 255.0, c.g / 255.0, c.b / 255.0};
}

int level_of(double sj) {
  const double t = std::isnan(sj) ? 0.0 : std::clamp(sj, 0.0, 1.0);
  return static_cast<int>(std::lround(t * (colour_levels - 1)));
}

using View = detail::PictureLayout;

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void quad_path(cairo_t* cr, const QuadMesh& mesh, const View& view, std::size_t q) {
  const auto& quad = mesh.quads[q];
  cairo_move_to(cr, view.x(mesh.nodes[quad[0]]), view.y(mesh.nodes[quad[0]]));
  for (std::size_t k = 1; k < 4; ++k) cairo_line_to(cr, view.x(mesh.nodes[quad[k]]), view.y(mesh.nodes[quad[k]]));
  cairo_close_path(cr);
}

void draw_quads(cairo_t* cr, const QuadMesh& mesh, const View& view, const std::vector<double>& sj) {
  const bool stroked = mesh.quads.size() <= max_stroked_quads;
  std::vector<std::vector<std::size_t>> by_level(colour_levels);
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) by_level[static_cast<std::size_t>(level_of(sj[q]))].push_back(q);
  cairo_save(cr);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  if (!stroked) cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (int level = 0; level < colour_levels; ++level) {
    const auto& quads = by_level[static_cast<std::size_t>(level)];
    if (quads.empty()) continue;
    const Rgb c = colour_at(static_cast<double>(level) / (colour_levels - 1));
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    for (std::size_t q : quads) quad_path(cr, mesh, view, q);
    cairo_fill(cr);
  }
  cairo_restore(cr);
  if (!stroked) return;
  cairo_set_source_rgb(cr, 0x33 / 255.0, 0x33 / 255.0, 0x33 / 255.0);
  cairo_set_line_width(cr, 0.5);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // Stroked in batches: cairo's stroker slows down more than linearly on one huge path.
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    quad_path(cr, mesh, view, q);
    if ((q + 1) % 256 == 0 || q + 1 == mesh.quads.size()) cairo_stroke(cr);
  }
}

void draw_edges(cairo_t* cr, const QuadMesh& mesh, const View& view, const std::vector<TaggedEdge>& edges,
                const Rgb& colour, double width) {
  if (edges.empty()) return;
  for (const TaggedEdge& e : edges) {
    cairo_move_to(cr, view.x(mesh.nodes[e.a]), view.y(mesh.nodes[e.a]));
    cairo_line_to(cr, view.x(mesh.nodes[e.b]), view.y(mesh.nodes[e.b]));
  }
  cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke(cr);
}

void set_colour(cairo_t* cr, const Rgb& c) { cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0); }

/// A tag's line style: its colour, leaders dashed.
void set_tag_style(cairo_t* cr, const detail::TagStyle& t) {
  set_colour(cr, t.colour);
  cairo_set_line_width(cr, detail::kTagLineWidth);
  const double dashes[] = {6.0, 3.0};
  cairo_set_dash(cr, dashes, t.leader ? 2 : 0, 0.0);
}

/// Edges of each tag in its colour, leaders first.
void draw_tag_edges(cairo_t* cr, const QuadMesh& mesh, const View& view, const std::vector<detail::TagStyle>& tags) {
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const bool leaders : {true, false}) {
    for (const detail::TagStyle& t : tags) {
      if (t.leader != leaders || t.edges.empty()) continue;
      for (const TaggedEdge* e : t.edges) {
        cairo_move_to(cr, view.x(mesh.nodes[e->a]), view.y(mesh.nodes[e->a]));
        cairo_line_to(cr, view.x(mesh.nodes[e->b]), view.y(mesh.nodes[e->b]));
      }
      set_tag_style(cr, t);
      cairo_stroke(cr);
    }
  }
  cairo_restore(cr);
}

void draw_tag_legend(cairo_t* cr, const std::vector<detail::TagStyle>& tags, double x, double y) {
  cairo_save(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 12);
  cairo_move_to(cr, x, y + 12);
  cairo_show_text(cr, "tags");
  double row = y + 20;
  for (std::size_t i = 0; i < tags.size() && i < detail::kMaxLegendTags; ++i, row += detail::kTagLegendRow) {
    cairo_move_to(cr, x, row + 8);
    cairo_line_to(cr, x + 20, row + 8);
    set_tag_style(cr, tags[i]);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x + 26, row + 12);
    cairo_show_text(cr, tags[i].label().c_str());
  }
  if (tags.size() > detail::kMaxLegendTags) {
    cairo_move_to(cr, x, row + 12);
    cairo_show_text(cr, ("+ " + std::to_string(tags.size() - detail::kMaxLegendTags) + " more tags").c_str());
  }
  cairo_restore(cr);
}

/// Node numbers (1-based) just above and right of each node, with a white halo.
void draw_node_ids(cairo_t* cr, const QuadMesh& mesh, const View& view, const std::vector<double>& fonts) {
  cairo_save(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const std::string text = std::to_string(i + 1);
    cairo_set_font_size(cr, fonts[i]);
    cairo_set_line_width(cr, 0.25 * fonts[i]);
    const double d = 0.2 * fonts[i];
    cairo_move_to(cr, view.x(mesh.nodes[i]) + d, view.y(mesh.nodes[i]) - d);
    cairo_text_path(cr, text.c_str());
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_stroke_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0x66 / 255.0);
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

void draw_legend(cairo_t* cr, double x, double y) {
  cairo_pattern_t* gradient = cairo_pattern_create_linear(0, y + legend_height, 0, y);
  for (std::size_t k = 0; k < stops.size(); ++k) {
    cairo_pattern_add_color_stop_rgb(gradient, 0.5 * static_cast<double>(k), stops[k].r / 255.0, stops[k].g / 255.0,
                                     stops[k].b / 255.0);
  }
  cairo_rectangle(cr, x, y, 20, legend_height);
  cairo_set_source(cr, gradient);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(gradient);
  cairo_set_source_rgb(cr, 0x33 / 255.0, 0x33 / 255.0, 0x33 / 255.0);
  cairo_set_line_width(cr, 0.5);
  cairo_stroke(cr);

  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 12);
  const std::array<std::pair<double, const char*>, 3> labels{{{0.0, "0"}, {0.5, "0.5"}, {1.0, "1"}}};
  for (const auto& [value, text] : labels) {
    cairo_move_to(cr, x + 26, y + (1.0 - value) * legend_height + 4);
    cairo_show_text(cr, text);
  }
  cairo_move_to(cr, x, y + legend_height + 18);
  cairo_show_text(cr, "scaled Jacobian");
}

cairo_status_t write_to_stream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

std::string fixed3(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

}  // namespace

void write_png(const QuadMesh& mesh, std::ostream& out) { write_png(mesh, out, PictureOptions{}); }

void write_png(const QuadMesh& mesh, std::ostream& out, const PictureOptions& picture) {
  const View view(mesh.nodes);
  const detail::PictureExtras extras = detail::picture_extras(mesh, picture, view);
  const std::vector<double> sj = scaled_jacobians(mesh);
  const double min_sj = sj.empty() ? 0.0 : *std::min_element(sj.begin(), sj.end());
  const double mean_sj = sj.empty() ? 0.0 : std::accumulate(sj.begin(), sj.end(), 0.0) / static_cast<double>(sj.size());
  const double legend_x = margin + view.width + margin + extras.legend_gap;
  const double width = std::round(legend_x + extras.legend_width);
  const double height = std::round(title_height + std::max(view.height, extras.legend_height) + margin);

  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(std::ceil(width * pixels_per_unit)),
                                             static_cast<int>(std::ceil(height * pixels_per_unit))),
                  &cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw OutputError(std::string("cannot create the picture: ") + cairo_status_to_string(cairo_surface_status(surface.get())), "");
  }
  Context context(cairo_create(surface.get()), &cairo_destroy);
  cairo_t* cr = context.get();
  cairo_scale(cr, pixels_per_unit, pixels_per_unit);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 16);
  cairo_move_to(cr, margin, 26);
  const std::string title = std::to_string(mesh.quads.size()) + " quads, " + std::to_string(mesh.nodes.size()) +
                            " nodes, min SJ " + fixed3(min_sj) + ", mean SJ " + fixed3(mean_sj) + extras.note;
  cairo_show_text(cr, title.c_str());

  draw_quads(cr, mesh, view, sj);
  if (picture.tags) {
    draw_tag_edges(cr, mesh, view, extras.tags);
  } else {
    draw_edges(cr, mesh, view, mesh.leader_edges, {0x1f / 255.0, 0x4e / 255.0, 0x9c / 255.0}, 1.5);
    draw_edges(cr, mesh, view, mesh.boundary_edges, {0, 0, 0}, 2.0);
  }
  if (extras.node_ids) draw_node_ids(cr, mesh, view, extras.node_fonts);
  draw_legend(cr, legend_x, title_height);
  if (picture.tags) draw_tag_legend(cr, extras.tags, legend_x, title_height + detail::kTagLegendTop);

  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    throw OutputError(std::string("drawing failed: ") + cairo_status_to_string(cairo_status(cr)), "");
  }
  cairo_surface_flush(surface.get());
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface.get(), write_to_stream, &out);
  if (status != CAIRO_STATUS_SUCCESS || !out) throw OutputError("writing failed", "");
  out.flush();
  if (!out) throw OutputError("writing failed", "");
}

}  // namespace quadsplit
