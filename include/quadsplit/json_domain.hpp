#pragma once
/// \file json_domain.hpp
/// Domains described by curves: straight lines, polylines, circular arcs,
/// circles and splines with node control per piece, leaders, names and size
/// sources. The native `.json` domain format (docs/input-format.md) reads
/// into this model, and a program can fill it directly and call discretize().

#include <iosfwd>
#include <string>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit {

/// The kind of a curve piece.
enum class PieceKind {
  Line,      ///< points: exactly 2
  Polyline,  ///< points: 2 or more; every point is a node
  Arc,       ///< centre, radius, start/end angle; or points: start, a point on the arc, end
  Circle,    ///< centre, radius, first node at start_deg; alone in its loop
  Spline,    ///< a smooth curve through points (2 or more)
};

/// How a spline runs through its points.
enum class SplineMethod {
  CatmullRom,  ///< centripetal Catmull-Rom: local, never overshoots into loops or cusps
  Natural,     ///< natural cubic spline (C2), chord-length parametrised
};

/// One piece of a loop or leader. A piece runs from its first point (or
/// start angle) to its last (or end angle); pieces of a chain may be given in
/// either direction, their ends must meet within the tolerance.
struct CurvePiece {
  PieceKind kind = PieceKind::Line;
  std::vector<Point> points;  ///< line, polyline, spline, three-point arc
  Point center;               ///< arc (centre form), circle
  double radius = 0.0;        ///< arc (centre form), circle
  double start_deg = 0.0;     ///< arc (centre form): start angle; circle: angle of the first node
  double end_deg = 0.0;       ///< arc (centre form): end angle; counter-clockwise if end > start
  SplineMethod method = SplineMethod::CatmullRom;
  /// Node control: nodes > 0 fixes the piece's edge count (its ratio taken
  /// from a graded size if one is given); otherwise size > 0 is the target
  /// edge length, graded geometrically to size_end at the piece's end when
  /// size_end > 0. Without either the chain's, then the domain's default
  /// size applies (and the size sources, where they ask for less).
  int nodes = 0;
  double size = 0.0;
  double size_end = 0.0;
  std::string name;  ///< boundary tag name; empty: the chain's name
};

/// A closed boundary: a chain of pieces whose ends meet.
struct CurveLoop {
  std::vector<CurvePiece> pieces;
  std::string name;   ///< default name of its pieces; empty: "outer" or "hole_<k>"
  double size = 0.0;  ///< default size of its pieces (0: the domain's)
};

/// An open chain of pieces inside the domain that mesh edges follow. An end
/// within the tolerance of a loop or another leader is joined to it (the
/// piece it touches gets a node there).
struct CurveLeader {
  std::vector<CurvePiece> pieces;
  std::string name;   ///< default name of its pieces; empty: "leader_<k>"
  double size = 0.0;  ///< default size of its pieces (0: the domain's)
};

/// A point (one entry in points) or a straight segment (two) that wants mesh
/// edges of about `size`, growing linearly with the distance d from it:
/// size + (growth - 1) * d.
struct CurveSizeSource {
  std::vector<Point> points;
  double size = 0.0;
  double growth = 1.2;
};

/// A domain described by curves: loops[0] is the outer boundary, every other
/// loop a hole inside it.
struct CurveDomain {
  std::vector<CurveLoop> loops;
  std::vector<CurveLeader> leaders;
  std::vector<CurveSizeSource> size_sources;
  double size = 0.0;  ///< default size of every piece (DiscretizeOptions::size replaces it)
  /// Ends of pieces meet when closer than tolerance * (the domain's bounding-box diagonal).
  double tolerance = 1e-6;
};

/// Options of discretize() and read_json_domain().
struct DiscretizeOptions {
  /// Default target edge length of the pieces whose own node control and
  /// chain give none (the CLI's --size); when > 0 it replaces the domain's
  /// own default CurveDomain::size. With neither, a line or polyline segment
  /// without node control is one edge and a curve is an error.
  double size = 0.0;
};

/// Turns a curve domain into a Domain: places nodes on every piece, joins
/// leaders, orients loops (outer counter-clockwise, holes clockwise), chooses
/// free edge counts so every part of the domain has an even boundary, turns
/// names into edge tags (tag_names) and copies the size sources. Validates
/// everything; throws InputError whose where() is a JSON pointer into the
/// model ("/loops/1/pieces/3/radius").
Domain discretize(const CurveDomain& domain, const DiscretizeOptions& options = {});

/// Reads a .json domain file (docs/input-format.md) and discretizes it.
/// Throws InputError whose where() is "FILE:LINE:COLUMN" (followed by the
/// JSON pointer of the offending value, when there is one).
Domain read_json_domain(const std::string& path, const DiscretizeOptions& options = {},
                        std::vector<std::string>* warnings = nullptr);

/// Same from a stream; `name` is used in messages.
Domain read_json_domain(std::istream& in, const std::string& name, const DiscretizeOptions& options = {},
                        std::vector<std::string>* warnings = nullptr);

/// Parses a .json domain text into the curve model without discretizing it.
CurveDomain parse_json_domain(const std::string& text, const std::string& name);

/// Reads a domain by its extension: ".json" with read_json_domain (size, if
/// > 0, replaces the file's default size), anything else with read_poly
/// (size subdivides the segments, 0 keeps them).
Domain read_domain(const std::string& path, double size = 0.0, std::vector<std::string>* warnings = nullptr);

}  // namespace quadsplit
