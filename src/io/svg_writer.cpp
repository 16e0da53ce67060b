// SVG drawing of a mesh: quads coloured by scaled Jacobian, boundary and leader
// edges on top (optionally coloured per tag, with a legend of tag names), node
// numbers (optional), a colour bar and a one-line summary as title.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "io/output_buffer.hpp"
#include "io/picture_labels.hpp"
#include "io/picture_layout.hpp"
#include "quadsplit/io.hpp"
#include "quadsplit/quality.hpp"

namespace quadsplit {
namespace {

constexpr double margin = detail::PictureLayout::margin;
constexpr double title_height = detail::PictureLayout::title_height;
constexpr double legend_height = detail::kLegendHeight;
constexpr std::size_t max_stroked_quads = detail::kMaxStrokedQuads;
using detail::Rgb;
constexpr const auto& stops = detail::kQualityStops;

/// "#rrggbb" for a colour component triple.
void write_colour(detail::OutputBuffer& out, const Rgb& c) {
  static constexpr char hex[] = "0123456789abcdef";
  out << '#';
  for (double v : {c.r, c.g, c.b}) {
    const auto byte = static_cast<unsigned>(std::lround(std::clamp(v, 0.0, 255.0)));
    out << hex[byte / 16] << hex[byte % 16];
  }
}


/// Text with the five XML special characters escaped.
void write_escaped(detail::OutputBuffer& out, const std::string& text) {
  for (const char c : text) {
    switch (c) {
      case '&': out << "&amp;"; break;
      case '<': out << "&lt;"; break;
      case '>': out << "&gt;"; break;
      case '"': out << "&quot;"; break;
      case '\'': out << "&apos;"; break;
      default: out << c;
    }
  }
}

/// Domain coordinates to SVG units (the layout shared with the PNG writer).
struct View : detail::PictureLayout {
  using PictureLayout::PictureLayout;
  void write(detail::OutputBuffer& out, const Point& p) const {
    out << detail::Fixed{x(p), 2} << ' ' << detail::Fixed{y(p), 2};
  }
};

void write_quads(detail::OutputBuffer& out, const QuadMesh& mesh, const View& view,
                 const std::vector<double>& sj) {
  if (mesh.quads.size() > max_stroked_quads) {
    out << "<g stroke=\"none\">\n";
  } else {
    out << "<g stroke=\"#333333\" stroke-width=\"0.5\" stroke-linejoin=\"round\">\n";
  }
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) {
    out << "<path d=\"M";
    for (std::size_t k = 0; k < 4; ++k) {
      out << (k == 0 ? " " : " L ");
      view.write(out, mesh.nodes[mesh.quads[i][k]]);
    }
    out << " Z\" fill=\"";
    write_colour(out, detail::quality_colour(sj[i]));
    out << "\"/>\n";
  }
  out << "</g>\n";
}

/// All edges as one path of separate segments.
void write_edges(detail::OutputBuffer& out, const QuadMesh& mesh, const View& view,
                 const std::vector<TaggedEdge>& edges, const char* colour, const char* width) {
  if (edges.empty()) return;
  out << "<path fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width
      << "\" stroke-linecap=\"round\" d=\"";
  for (const TaggedEdge& e : edges) {
    out << "M ";
    view.write(out, mesh.nodes[e.a]);
    out << " L ";
    view.write(out, mesh.nodes[e.b]);
    out << ' ';
  }
  out << "\"/>\n";
}

/// Edges of each tag in its colour, leaders dashed, leaders first.
void write_tag_edges(detail::OutputBuffer& out, const QuadMesh& mesh, const View& view,
                     const std::vector<detail::TagStyle>& tags) {
  for (const bool leaders : {true, false}) {
    for (const detail::TagStyle& t : tags) {
      if (t.leader != leaders || t.edges.empty()) continue;
      out << "<path fill=\"none\" stroke=\"";
      write_colour(out, t.colour);
      out << "\" stroke-width=\"" << detail::kTagLineWidth << '"';
      if (t.leader) out << " stroke-dasharray=\"6 3\"";
      out << " stroke-linecap=\"round\" d=\"";
      for (const TaggedEdge* e : t.edges) {
        out << "M ";
        view.write(out, mesh.nodes[e->a]);
        out << " L ";
        view.write(out, mesh.nodes[e->b]);
        out << ' ';
      }
      out << "\"/>\n";
    }
  }
}

/// The tag legend below the colour bar: a line sample and the name per tag.
void write_tag_legend(detail::OutputBuffer& out, const std::vector<detail::TagStyle>& tags, double x, double y) {
  out << "<g class=\"tags\" font-family=\"sans-serif\" font-size=\"12\">\n<text x=\"" << x << "\" y=\"" << y + 12
      << "\">tags</text>\n";
  double row = y + 20;
  for (std::size_t i = 0; i < tags.size() && i < detail::kMaxLegendTags; ++i, row += detail::kTagLegendRow) {
    const detail::TagStyle& t = tags[i];
    out << "<path d=\"M " << x << ' ' << row + 8 << " L " << x + 20 << ' ' << row + 8 << "\" stroke=\"";
    write_colour(out, t.colour);
    out << "\" stroke-width=\"" << detail::kTagLineWidth << '"';
    if (t.leader) out << " stroke-dasharray=\"6 3\"";
    out << "/>\n<text x=\"" << x + 26 << "\" y=\"" << row + 12 << "\">";
    write_escaped(out, t.label());
    out << "</text>\n";
  }
  if (tags.size() > detail::kMaxLegendTags) {
    out << "<text x=\"" << x << "\" y=\"" << row + 12 << "\">+ " << tags.size() - detail::kMaxLegendTags
        << " more tags</text>\n";
  }
  out << "</g>\n";
}

/// Node numbers (1-based) just above and right of each node, with a white halo.
void write_node_ids(detail::OutputBuffer& out, const QuadMesh& mesh, const View& view,
                    const std::vector<double>& fonts) {
  out << "<g class=\"node-ids\" font-family=\"sans-serif\" fill=\"#000066\" stroke=\"#ffffff\" "
         "paint-order=\"stroke\">\n";
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const double d = 0.2 * fonts[i];
    out << "<text x=\"" << detail::Fixed{view.x(mesh.nodes[i]) + d, 2} << "\" y=\""
        << detail::Fixed{view.y(mesh.nodes[i]) - d, 2} << "\" font-size=\"" << detail::Fixed{fonts[i], 2}
        << "\" stroke-width=\"" << detail::Fixed{0.25 * fonts[i], 2} << "\">" << i + 1 << "</text>\n";
  }
  out << "</g>\n";
}

void write_legend(detail::OutputBuffer& out, double x, double y) {
  out << "<defs><linearGradient id=\"sj\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (std::size_t k = 0; k < stops.size(); ++k) {
    out << "<stop offset=\"" << detail::Fixed{0.5 * static_cast<double>(k), 1} << "\" stop-color=\"";
    write_colour(out, stops[k]);
    out << "\"/>";
  }
  out << "</linearGradient></defs>\n";
  out << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"20\" height=\"" << legend_height
      << "\" fill=\"url(#sj)\" stroke=\"#333333\" stroke-width=\"0.5\"/>\n";
  out << "<g font-family=\"sans-serif\" font-size=\"12\">\n";
  for (const double value : {0.0, 0.5, 1.0}) {
    out << "<text x=\"" << x + 26 << "\" y=\"" << y + (1.0 - value) * legend_height + 4 << "\">" << value
        << "</text>\n";
  }
  out << "<text x=\"" << x << "\" y=\"" << y + legend_height + 18 << "\">scaled Jacobian</text>\n</g>\n";
}

}  // namespace

void write_svg(const QuadMesh& mesh, std::ostream& stream) { write_svg(mesh, stream, PictureOptions{}); }

void write_svg(const QuadMesh& mesh, std::ostream& stream, const PictureOptions& picture) {
  const View view(mesh.nodes);
  const detail::PictureExtras extras = detail::picture_extras(mesh, picture, view);
  const std::vector<double> sj = scaled_jacobians(mesh);
  // The title's figures, as in summarize_quality (0 for an empty mesh).
  const double min_sj = sj.empty() ? 0.0 : *std::min_element(sj.begin(), sj.end());
  const double mean_sj = sj.empty() ? 0.0 : std::accumulate(sj.begin(), sj.end(), 0.0) / static_cast<double>(sj.size());
  const double legend_x = margin + view.width + margin + extras.legend_gap;
  const double width = legend_x + extras.legend_width;
  const double height = title_height + std::max(view.height, extras.legend_height) + margin;

  detail::OutputBuffer out(stream);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << detail::Fixed{width, 0} << "\" height=\"" << detail::Fixed{height, 0} << "\" viewBox=\"0 0 "
      << detail::Fixed{width, 0} << ' ' << detail::Fixed{height, 0} << "\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  out << "<text x=\"" << margin << "\" y=\"26\" font-family=\"sans-serif\" font-size=\"16\">"
      << mesh.quads.size() << " quads, " << mesh.nodes.size() << " nodes, min SJ "
      << detail::Fixed{min_sj, 3} << ", mean SJ "
      << detail::Fixed{mean_sj, 3};
  write_escaped(out, extras.note);
  out << "</text>\n";
  write_quads(out, mesh, view, sj);
  if (picture.tags) {
    write_tag_edges(out, mesh, view, extras.tags);
  } else {
    write_edges(out, mesh, view, mesh.leader_edges, "#1f4e9c", "1.5");
    write_edges(out, mesh, view, mesh.boundary_edges, "#000000", "2");
  }
  if (extras.node_ids) write_node_ids(out, mesh, view, extras.node_fonts);
  write_legend(out, legend_x, title_height);
  if (picture.tags) write_tag_legend(out, extras.tags, legend_x, title_height + detail::kTagLegendTop);
  out << "</svg>\n";
  out.finish();
}

}  // namespace quadsplit
