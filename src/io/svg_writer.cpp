// SVG drawing of a mesh: quads coloured by scaled Jacobian, boundary and leader
// edges on top, a colour bar and a one-line summary as title.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "io/output_buffer.hpp"
#include "io/picture_layout.hpp"
#include "quadsplit/io.hpp"
#include "quadsplit/quality.hpp"

namespace quadsplit {
namespace {

constexpr double margin = detail::PictureLayout::margin;
constexpr double title_height = detail::PictureLayout::title_height;
constexpr double legend_width = detail::kLegendWidth;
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

void write_svg(const QuadMesh& mesh, std::ostream& stream) {
  const View view(mesh.nodes);
  const std::vector<double> sj = scaled_jacobians(mesh);
  // The title's figures, as in summarize_quality (0 for an empty mesh).
  const double min_sj = sj.empty() ? 0.0 : *std::min_element(sj.begin(), sj.end());
  const double mean_sj = sj.empty() ? 0.0 : std::accumulate(sj.begin(), sj.end(), 0.0) / static_cast<double>(sj.size());
  const double width = margin + view.width + margin + legend_width;
  const double height = title_height + std::max(view.height, legend_height + 30) + margin;

  detail::OutputBuffer out(stream);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << detail::Fixed{width, 0} << "\" height=\"" << detail::Fixed{height, 0} << "\" viewBox=\"0 0 "
      << detail::Fixed{width, 0} << ' ' << detail::Fixed{height, 0} << "\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  out << "<text x=\"" << margin << "\" y=\"26\" font-family=\"sans-serif\" font-size=\"16\">"
      << mesh.quads.size() << " quads, " << mesh.nodes.size() << " nodes, min SJ "
      << detail::Fixed{min_sj, 3} << ", mean SJ "
      << detail::Fixed{mean_sj, 3} << "</text>\n";
  write_quads(out, mesh, view, sj);
  write_edges(out, mesh, view, mesh.leader_edges, "#1f4e9c", "1.5");
  write_edges(out, mesh, view, mesh.boundary_edges, "#000000", "2");
  write_legend(out, margin + view.width + margin, title_height);
  out << "</svg>\n";
  out.finish();
}

}  // namespace quadsplit
