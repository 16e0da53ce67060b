#pragma once
// What the SVG and PNG pictures draw besides the quads (PictureOptions): the
// boundary and leader edges per tag with their colours and legend names, and
// whether node numbers are drawn (and in what size) or left out with a note.
// Both writers take everything from here, so the two pictures agree.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "io/msh_common.hpp"
#include "io/picture_layout.hpp"
#include "quadsplit/io.hpp"

namespace quadsplit::detail {

/// One tag's edges in the picture.
struct TagStyle {
  std::string name;  ///< display name (valid UTF-8, no control characters, at most 40 characters)
  bool leader = false;
  Rgb colour;
  std::vector<const TaggedEdge*> edges;
  /// The legend's text: the name, "(leader)" added for leader tags.
  std::string label() const { return leader ? name + " (leader)" : name; }
};

/// Tag colours: dark and saturated, apart from the red-yellow-green quality fill.
constexpr std::array<Rgb, 8> kTagColours{{{31, 119, 180},
                                          {148, 103, 189},
                                          {227, 119, 194},
                                          {23, 190, 207},
                                          {140, 86, 75},
                                          {34, 34, 34},
                                          {127, 127, 127},
                                          {57, 59, 121}}};

constexpr std::size_t kMaxLegendTags = 24;      ///< legend entries; the rest are counted
constexpr double kTagLineWidth = 3.0;           ///< tagged edges, picture units
constexpr double kTagLegendTop = kLegendHeight + 40;  ///< below the colour bar and its label
constexpr double kTagLegendRow = 16.0;

/// `name` made safe to show: invalid UTF-8 bytes and control characters become
/// '?', and at most `max_chars` characters are kept ("..." marks a cut).
inline std::string display_name(const std::string& name, std::size_t max_chars = 40) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < name.size();) {
    const auto c = static_cast<unsigned char>(name[i]);
    std::size_t length = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    bool valid = length > 0 && i + length <= name.size();
    for (std::size_t k = 1; valid && k < length; ++k) valid = (static_cast<unsigned char>(name[i + k]) >> 6) == 2;
    if (chars == max_chars) {
      out += "...";
      break;
    }
    if (!valid) {
      out += '?';
      ++i;
    } else if (length == 1 && (c < 0x20 || c == 0x7f)) {
      out += '?';
      ++i;
    } else {
      out.append(name, i, length);
      i += length;
    }
    ++chars;
  }
  return out;
}

/// Characters of a UTF-8 string (for the legend width estimate).
inline std::size_t utf8_length(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) >> 6) != 2; }));
}

struct PictureExtras {
  std::vector<TagStyle> tags;  ///< empty unless PictureOptions::tags
  bool node_ids = false;            ///< draw node numbers
  std::vector<double> node_fonts;   ///< font size of each node's number, picture units
  std::string note;            ///< appended to the title ("" or "; node numbers left out: ...")
  double legend_gap = 0.0;  ///< extra room before the legend column (node numbers on the right edge)
  double legend_width = kLegendWidth;
  double legend_height = kLegendHeight + 30;  ///< the whole legend column

  std::size_t legend_rows() const { return std::min(tags.size(), kMaxLegendTags) + (tags.size() > kMaxLegendTags); }
};

inline PictureExtras picture_extras(const QuadMesh& mesh, const PictureOptions& options, const PictureLayout& view) {
  PictureExtras x;
  if (options.tags) {
    std::size_t boundary_count = 0;
    std::vector<Curve> curves = all_curves(mesh, &boundary_count);
    for (std::size_t i = 0; i < curves.size(); ++i) {
      TagStyle t;
      t.leader = i >= boundary_count;
      // The tag's own name (the curve's is made safe for Gmsh), else "boundary_<tag>" / "leader_<tag>".
      const int tag = curves[i].edges.front()->tag;
      const auto named = mesh.tag_names.find(tag);
      t.name = display_name(named != mesh.tag_names.end() ? named->second
                                                          : (t.leader ? "leader_" : "boundary_") + std::to_string(tag));
      t.colour = kTagColours[i % kTagColours.size()];
      t.edges = std::move(curves[i].edges);
      x.tags.push_back(std::move(t));
    }
    std::size_t longest = 12;
    for (const TagStyle& t : x.tags) longest = std::max(longest, utf8_length(t.label()));
    // About 7 units per character at font size 12.
    x.legend_width = std::max(kLegendWidth, 26.0 + 7.0 * static_cast<double>(longest) + 10.0);
    x.legend_height = kTagLegendTop + 20 + kTagLegendRow * static_cast<double>(x.legend_rows()) + 10;
  }
  if (options.node_ids) {
    const std::size_t n = mesh.nodes.size();
    if (n > PictureOptions::max_labelled_nodes) {
      x.note = "; node numbers left out: " + std::to_string(n) + " nodes > " +
               std::to_string(PictureOptions::max_labelled_nodes);
    } else if (n > 0) {
      // Per node, from its shortest quad edge e (picture units): the text
      // (about 0.55 font wide per digit) fits in 0.8 e and is at most 0.6 e
      // high; 2.5 to 10 units.
      std::vector<double> shortest(n, std::numeric_limits<double>::infinity());
      for (const auto& q : mesh.quads) {
        for (std::size_t k = 0; k < 4; ++k) {
          const Point& a = mesh.nodes[q[k]];
          const Point& b = mesh.nodes[q[(k + 1) % 4]];
          const double length = std::hypot(view.x(a) - view.x(b), view.y(a) - view.y(b));
          shortest[q[k]] = std::min(shortest[q[k]], length);
          shortest[q[(k + 1) % 4]] = std::min(shortest[q[(k + 1) % 4]], length);
        }
      }
      x.node_fonts.resize(n);
      double largest = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double digits = static_cast<double>(std::to_string(i + 1).size());
        const double e = shortest[i];
        x.node_fonts[i] = std::clamp(std::min(0.6 * e, 0.8 * e / (0.55 * digits)), 2.5, 10.0);
        largest = std::max(largest, x.node_fonts[i]);
      }
      x.node_ids = true;
      x.legend_gap = 2.5 * largest;
    }
  }
  return x;
}

}  // namespace quadsplit::detail
